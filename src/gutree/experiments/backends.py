"""Execution backends: in-process, a local process pool, and Ray tasks.

Every backend runs the same pure trial function on the same specs, so the records do not
depend on the backend, the number of workers or the completion order (the store sorts
them). Specs are sent in small chunks (a few trials a task) so that the per-task overhead
stays low while a killed run loses at most the chunks in flight; worker processes live for
the whole run, so imports and compiled (numba) caches are paid once per worker.

Extensions reach every worker through their entry points (``gutree.policies.registry``):
a worker reads the installed distributions' metadata like any other process, so nothing
is imported by hand. A local worker does not import the user's ``__main__`` module either
(:func:`main_hidden`), so a script needs no ``if __name__ == "__main__":`` guard, unless
the trial function or a run-time registration lives in that script (then Python's spawn
rule applies: the worker imports it, and the guard is needed).
"""

from __future__ import annotations

import contextlib
import functools
import multiprocessing
import os
import signal
import sys
import threading
import time
import types
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any, Generic, Protocol, TypeVar

from gutree.errors import BackendUnavailableError, ConfigError, GutreeError
from gutree.experiments.spec import TrialSpec
from gutree.experiments.trial import Record, TrialFn

BACKENDS: tuple[str, ...] = ("local", "ray")


#: How often a pool worker checks that the run that started it is still alive (seconds).
PARENT_POLL_SECONDS = 0.5


def exit_with_parent(parent_pid: int) -> None:
    """Pool-worker initializer: ignore Ctrl-C, and exit when the parent run dies.

    A run killed with SIGKILL cannot shut its pool down, and a worker blocked on the task
    queue never sees end-of-file (every worker holds that queue's write end too), so
    without this it would linger for ever. A daemon thread polls the parent's pid.
    Ctrl-C at a terminal reaches every process of the group; only the parent handles it
    (it stops the workers, see :func:`stop_workers`), so no worker prints a traceback.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(PARENT_POLL_SECONDS)
        os._exit(1)

    threading.Thread(target=watch, name="gutree-parent-watch", daemon=True).start()


def stop_workers(pool: ProcessPoolExecutor) -> None:
    """Cancel the queued chunks and terminate the workers (their trials in flight are
    lost; every stored chunk is already durable)."""
    pool.shutdown(wait=False, cancel_futures=True)
    processes: dict[int, Any] = getattr(pool, "_processes", None) or {}
    for process in list(processes.values()):
        process.terminate()


def workers_need_main(trial_fn: Callable[..., Any]) -> bool:
    """True if worker processes must import ``__main__``: the trial function (or task; the
    function a ``functools.partial`` calls, or a wrapper's ``__wrapped__``), or a policy
    registered at run time, was defined there."""
    from gutree.policies.registry import registered_in_main

    fn: Any = trial_fn
    while isinstance(fn, functools.partial) or hasattr(fn, "__wrapped__"):
        # (a wrapper, e.g. the runner's TimedTrial, says what it calls by ``__wrapped__``)
        fn = fn.func if isinstance(fn, functools.partial) else fn.__wrapped__
    return getattr(fn, "__module__", None) == "__main__" or registered_in_main()


@contextlib.contextmanager
def main_hidden(hide: bool) -> Iterator[None]:
    """While worker processes start (``spawn``/``forkserver``), show them an empty
    ``__main__``, so they do not import the user's script (which, without an ``if
    __name__ == "__main__":`` guard, would run again in every worker)."""
    if not hide:
        yield
        return
    real = sys.modules["__main__"]
    sys.modules["__main__"] = types.ModuleType("__main__")
    try:
        yield
    finally:
        sys.modules["__main__"] = real


def run_chunk(trial_fn: TrialFn, specs: Sequence[TrialSpec]) -> list[Record]:
    """Run the trials of one chunk in order (the task every backend executes)."""
    return [trial_fn(spec) for spec in specs]


T = TypeVar("T")


def run_task(task: Callable[[], T]) -> T:
    """Run one shared task (what a worker executes for :meth:`LocalBackend.share`)."""
    return task()


@dataclass
class SharedTasks(Generic[T]):
    """Tasks handed to a pool's workers and shared with this process
    (:meth:`LocalBackend.share`): :meth:`results` runs here, in order, each task no
    worker has started yet, and waits for the others; ``futures[i]`` None: task ``i``
    runs here."""

    tasks: Sequence[Callable[[], T]]
    futures: Sequence[Future[T] | None]

    @classmethod
    def here(cls, tasks: Sequence[Callable[[], T]]) -> SharedTasks[T]:
        """Every task to run in this process (no pool to share them with)."""
        return cls(tasks, [None] * len(tasks))

    def results(self) -> list[T]:
        """Every task's result, in the order of :attr:`tasks`. A worker that dies is a
        one-line error; on any error the tasks not started are cancelled."""
        done: dict[int, T] = {}
        try:
            for i, (task, future) in enumerate(zip(self.tasks, self.futures, strict=True)):
                if future is None or future.cancel():  # no worker has it: run it here
                    done[i] = task()
            for i, future in enumerate(self.futures):
                if i not in done:
                    assert future is not None
                    done[i] = future.result()
        except BrokenProcessPool as exc:
            raise GutreeError(
                f"backend local: a worker process died ({exc}); rerun the same command"
            ) from exc
        finally:
            self.cancel()
        return [done[i] for i in range(len(self.tasks))]

    def cancel(self) -> None:
        """Cancel the tasks no worker has started (the caller no longer wants them)."""
        for future in self.futures:
            if future is not None:
                future.cancel()


def chunked(specs: Sequence[TrialSpec], size: int) -> list[list[TrialSpec]]:
    """Split ``specs`` into consecutive chunks of at most ``size`` specs."""
    if size < 1:
        raise ConfigError(f"chunk_size: must be >= 1, got {size}")
    return [list(specs[i : i + size]) for i in range(0, len(specs), size)]


def auto_chunk_size(n_specs: int, workers: int, max_chunk: int = 4) -> int:
    """About eight chunks per worker, between 1 and ``max_chunk`` trials each."""
    return max(1, min(max_chunk, n_specs // max(1, workers * 8)))


def available_cores() -> int:
    """The cores this process may use (``sched_getaffinity`` where it exists)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


class Backend(Protocol):
    """Runs trial specs and yields finished records chunk by chunk, in any order."""

    name: str

    def run(self, specs: Sequence[TrialSpec], trial_fn: TrialFn) -> Iterator[list[Record]]:
        """Yield the records of each finished chunk."""


@dataclass
class LocalBackend:
    """A pool of worker processes (``spawn`` context); one worker runs in-process.

    Parameters
    ----------
    workers
        Worker processes (>= 1); default all available cores.
    chunk_size
        Trials per task; default :func:`auto_chunk_size`.
    start_method
        ``"spawn"`` (default) or ``"forkserver"``; never ``fork`` (unsafe with threads).
    """

    workers: int = field(default_factory=available_cores)
    chunk_size: int | None = None
    start_method: str = "spawn"
    name: str = "local"
    #: While :meth:`kept`: the pool its runs share and whether its workers started with
    #: ``__main__`` hidden (:func:`main_hidden`), else ``None``.
    _kept: tuple[ProcessPoolExecutor, bool] | None = field(
        default=None, init=False, repr=False, compare=False
    )
    _keeping: bool = field(default=False, init=False, repr=False, compare=False)
    #: Held while a pool is chosen and tasks are submitted to it (the workers start then,
    #: with ``__main__`` swapped): a run and :meth:`share` may be called from two threads.
    _lock: threading.Lock = field(
        default_factory=threading.Lock, init=False, repr=False, compare=False
    )

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise ConfigError(f"workers: must be >= 1, got {self.workers}")
        if self.start_method not in ("spawn", "forkserver"):
            raise ConfigError(
                f"start_method: must be 'spawn' or 'forkserver', got {self.start_method!r}"
            )

    @contextlib.contextmanager
    def kept(self) -> Iterator[LocalBackend]:
        """Within the block, the runs share one pool of workers: they start (imports,
        compiled caches loaded) once for all of them (a sweep's trials, then its replays)
        and stop when the block ends. A run that fails or is interrupted stops them; the
        next run starts new ones."""
        self._keeping = True
        try:
            yield self
        finally:
            self._keeping = False
            kept, self._kept = self._kept, None
            if kept is not None:
                kept[0].shutdown(wait=True)

    def _pool(self, hide: bool) -> ProcessPoolExecutor:
        """The kept pool if its workers saw ``__main__`` as this run needs, else a new one
        (kept for the next run while :meth:`kept`)."""
        if self._kept is not None:
            if self._kept[1] == hide:
                return self._kept[0]
            self._kept[0].shutdown(wait=True)
            self._kept = None
        pool = ProcessPoolExecutor(
            max_workers=self.workers,
            mp_context=multiprocessing.get_context(self.start_method),
            initializer=exit_with_parent,
            initargs=(os.getpid(),),
        )
        if self._keeping:
            self._kept = (pool, hide)
        return pool

    def run(self, specs: Sequence[TrialSpec], trial_fn: TrialFn) -> Iterator[list[Record]]:
        """Yield finished chunks as they complete."""
        size = self.chunk_size or auto_chunk_size(len(specs), self.workers)
        chunks = chunked(specs, size)
        if not chunks:
            return
        if self.workers == 1:
            for chunk in chunks:
                yield run_chunk(trial_fn, chunk)
            return
        hide = not workers_need_main(trial_fn)
        with self._lock:
            pool = self._pool(hide)
            kept = self._kept is not None and self._kept[0] is pool
        try:
            with self._lock, main_hidden(hide):  # the workers start on submit
                pending: set[Future[list[Record]]] = {
                    pool.submit(run_chunk, trial_fn, chunk) for chunk in chunks
                }
            try:
                while pending:
                    done, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for future in done:
                        yield future.result()
            except BrokenProcessPool as exc:
                raise GutreeError(
                    f"backend local: a worker process died ({exc}); finished trials are kept,"
                    " rerun the same command to resume"
                ) from exc
            finally:
                for future in pending:
                    future.cancel()
        except BaseException:  # Ctrl-C, a dead worker, or the consumer closed the generator
            stop_workers(pool)
            if kept:
                self._kept = None
            raise
        if not kept:
            pool.shutdown(wait=True)

    def share(self, tasks: Sequence[Callable[[], T]]) -> SharedTasks[T]:
        """Hand ``tasks`` (no argument, picklable) to the kept pool's workers, queued after
        the work already given to them, and return them shared with this process
        (:meth:`SharedTasks.results`): whoever is free first runs a task, so the
        workers take some when their runs end before this process is done, and none
        otherwise. Outside :meth:`kept` (no pool to share) or with one worker, every
        task runs in this process. The results do not depend on where a task ran."""
        if self.workers == 1 or not self._keeping or not tasks:
            return SharedTasks.here(tasks)
        hide = not any(workers_need_main(task) for task in tasks)
        with self._lock:
            pool = self._pool(hide)
            with main_hidden(hide):
                futures = [pool.submit(run_task, task) for task in tasks]
        return SharedTasks(tasks, futures)


def share(backend: Backend | None, tasks: Sequence[Callable[[], T]]) -> SharedTasks[T]:
    """:meth:`LocalBackend.share` on a local backend; otherwise (none, Ray) every task
    runs in this process."""
    if isinstance(backend, LocalBackend):
        return backend.share(tasks)
    return SharedTasks.here(tasks)


def _import_ray() -> Any:
    try:
        import ray
    except ImportError as exc:
        raise BackendUnavailableError(
            "backend ray: the 'ray' package is not installed (pip install 'gutree[ray]')"
        ) from exc
    return ray


@dataclass
class RayBackend:
    """Trials as Ray tasks, on a local Ray (started here) or a cluster at ``address``.

    Parameters
    ----------
    address
        A Ray cluster address (``"auto"``, ``"ray://host:10001"``); ``None`` starts a local
        Ray with ``num_cpus`` CPUs and shuts it down after the run.
    num_cpus
        CPUs of a local Ray; ignored with ``address``.
    chunk_size
        Trials per task.
    runtime_env
        Passed to ``ray.init`` (e.g. ``env_vars`` for workers).
    """

    address: str | None = None
    num_cpus: int | None = None
    chunk_size: int | None = None
    runtime_env: dict[str, Any] | None = None
    name: str = "ray"

    def run(self, specs: Sequence[TrialSpec], trial_fn: TrialFn) -> Iterator[list[Record]]:
        """Yield finished chunks as their tasks complete."""
        ray = _import_ray()
        started = False
        if not ray.is_initialized():
            kwargs: dict[str, Any] = {
                "include_dashboard": False,
                "log_to_driver": False,
                "configure_logging": False,
            }
            if self.address is not None:
                kwargs["address"] = self.address
            elif self.num_cpus is not None:
                kwargs["num_cpus"] = self.num_cpus
            if self.runtime_env is not None:
                kwargs["runtime_env"] = self.runtime_env
            ray.init(**kwargs)
            started = True
        try:
            cpus = int(ray.cluster_resources().get("CPU", 1))
            size = self.chunk_size or auto_chunk_size(len(specs), cpus)
            task = ray.remote(run_chunk)
            refs = [task.remote(trial_fn, chunk) for chunk in chunked(specs, size)]
            while refs:
                done, refs = ray.wait(refs, num_returns=1)
                for ref in done:
                    yield ray.get(ref)
        finally:
            if started:
                ray.shutdown()


def make_backend(
    name: str,
    workers: int | None = None,
    address: str | None = None,
    chunk_size: int | None = None,
) -> Backend:
    """A backend by CLI name: ``local`` (process pool) or ``ray``."""
    if name == "local":
        if address is not None:
            raise ConfigError("address: only valid with --backend ray")
        return LocalBackend(workers=workers or available_cores(), chunk_size=chunk_size)
    if name == "ray":
        _import_ray()
        return RayBackend(address=address, num_cpus=workers, chunk_size=chunk_size)
    raise ConfigError(f"backend: must be one of {', '.join(BACKENDS)}, got {name!r}")

"""Tasks shared between a kept pool's workers and this process (``LocalBackend.share``):
the same results wherever a task runs; this process runs those no worker has started."""

from __future__ import annotations

import os
from concurrent.futures import Future, wait
from functools import partial

import pytest

from gutree.experiments.backends import (
    LocalBackend,
    RayBackend,
    SharedTasks,
    share,
    workers_need_main,
)
from gutree.experiments.runner import TimedTrial
from gutree.experiments.trial import run_trial_record

POWERS = [partial(pow, 2, k) for k in range(6)]


def test_a_task_no_worker_has_started_runs_here() -> None:
    queued: Future[str] = Future()  # pending: this process may take it
    started: Future[str] = Future()
    assert started.set_running_or_notify_cancel()  # a worker has it
    started.set_result("worker")
    shared = SharedTasks([lambda: "here", lambda: "not run here"], [queued, started])
    assert shared.results() == ["here", "worker"]
    assert queued.cancelled()


def test_on_a_kept_pool_the_workers_run_them_with_the_same_results() -> None:
    backend = LocalBackend(workers=2)
    with backend.kept():
        shared = backend.share([os.getpid, os.getpid, *POWERS])
        assert all(f is not None for f in shared.futures)
        wait([f for f in shared.futures if f is not None])  # every one taken by a worker
        pids, powers = shared.results()[:2], shared.results()[2:]
        assert os.getpid() not in pids
        assert backend._kept is not None and set(pids) <= set(backend._kept[0]._processes)
        assert powers == [2**k for k in range(6)]
        again = backend.share(POWERS)  # taken by whoever is free first
        assert again.results() == [2**k for k in range(6)]


@pytest.mark.parametrize(
    "backend",
    [LocalBackend(workers=2), LocalBackend(workers=1), RayBackend(), None],
    ids=["not kept", "one worker", "ray", "none"],
)
def test_without_a_kept_pool_every_task_runs_here(backend: object) -> None:
    shared = share(backend, [os.getpid, *POWERS])  # type: ignore[arg-type]
    assert list(shared.futures) == [None] * 7
    assert shared.results() == [os.getpid(), *[2**k for k in range(6)]]


def test_a_failing_task_raises_its_error_wherever_it_ran() -> None:
    backend = LocalBackend(workers=2)
    with backend.kept():
        shared = backend.share([partial(int, "x"), *POWERS])
        wait([f for f in shared.futures if f is not None][:1])
        with pytest.raises(ValueError, match="invalid literal"):
            shared.results()
        left = [f for f in shared.futures if f is not None and not (f.done() or f.running())]
        assert not left  # none left queued: cancelled, or with a worker
    here = share(None, [partial(int, "x")])
    with pytest.raises(ValueError, match="invalid literal"):
        here.results()


def test_a_task_of_main_needs_main_in_the_workers() -> None:
    def task() -> int:
        return 1

    task.__module__ = "__main__"
    assert workers_need_main(partial(task)) and workers_need_main(task)
    assert not workers_need_main(partial(pow, 2, 3))


def test_a_timed_main_trial_function_needs_main() -> None:
    """The runner wraps the trial function in TimedTrial: the backend looks through it
    (``__wrapped__``), so a trial function of a script's ``__main__`` is imported by the
    workers (it was not: the workers could not unpickle it)."""

    def trial(spec):  # type: ignore[no-untyped-def]
        return {}

    trial.__module__ = "__main__"
    assert workers_need_main(TimedTrial(trial)) and workers_need_main(partial(TimedTrial(trial)))
    assert not workers_need_main(TimedTrial(run_trial_record))

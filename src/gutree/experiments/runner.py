"""Run a list of trial specs on a backend into a store, with resume, progress and timing."""

from __future__ import annotations

import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gutree.errors import GutreeError
from gutree.experiments.backends import Backend
from gutree.experiments.progress import RunProgress
from gutree.experiments.runinfo import RunInfo
from gutree.experiments.spec import TrialSpec
from gutree.experiments.store import TrialStore, read_log, record_key, write_tables
from gutree.experiments.trial import Record, TrialFn, default_trial_fn

#: Key under which :class:`TimedTrial` returns a trial's wall time; taken out of the record
#: before it is stored (wall times go to ``run.json``).
WALL_TIME_KEY = "_wall_time_s"


@dataclass(frozen=True)
class RunStats:
    """What one invocation did: trials requested, skipped (already stored), run, time."""

    total: int
    skipped: int
    ran: int
    seconds: float

    @property
    def rate(self) -> float:
        """Trials per second of this invocation (0 when nothing ran)."""
        return self.ran / self.seconds if self.seconds > 0 and self.ran else 0.0

    def line(self) -> str:
        """One line for the terminal."""
        return (
            f"{self.ran} trials run in {self.seconds:.1f} s ({self.rate:.2f} trials/s), "
            f"{self.skipped} already finished, {self.total} in all"
        )


class RunInterrupted(GutreeError):
    """Ctrl-C (``KeyboardInterrupt``) during a run, re-raised with a message saying how
    many trials are saved and how to resume. A ``GutreeError``, not a
    ``KeyboardInterrupt``, so that the CLI sees it (typer turns a ``KeyboardInterrupt``
    into a bare exit status 130); ``__cause__`` is the original interrupt."""

    def __init__(self, saved: int, total: int, out_dir: Path) -> None:
        super().__init__(
            f"{saved}/{total} trials saved in {out_dir}; rerun the same command to resume"
        )
        self.saved, self.total, self.out_dir = saved, total, out_dir


@dataclass(frozen=True)
class TimedTrial:
    """A trial function that also returns its wall time (under :data:`WALL_TIME_KEY`)."""

    fn: TrialFn

    @property
    def __wrapped__(self) -> TrialFn:
        """The timed function (``inspect.unwrap``'s convention): the backends look at its
        module (a trial function defined in a script's ``__main__`` needs the workers to
        import it, :func:`~gutree.experiments.backends.workers_need_main`)."""
        return self.fn

    def __call__(self, spec: TrialSpec) -> Record:
        start = time.perf_counter()
        record = dict(self.fn(spec))
        record[WALL_TIME_KEY] = time.perf_counter() - start
        return record


def pop_wall_times(records: Sequence[Record]) -> list[tuple[str, int, float]]:
    """Take the wall times out of ``records`` (in place); return ``(cell, trial, s)``."""
    times = []
    for record in records:
        seconds = record.pop(WALL_TIME_KEY, None)
        if seconds is not None:
            cell, trial = record_key(record)
            times.append((cell, trial, float(seconds)))
    return times


def saved_count(store: TrialStore, specs: Sequence[TrialSpec]) -> int:
    """How many of ``specs`` are in the store's log on disk (complete lines only)."""
    keys = {s.key for s in specs}
    return len({record_key(r) for r in read_log(store.log_path)} & keys)


def _consume(chunks: Iterator[list[Record]], store: TrialStore, info: RunInfo, bar: Any) -> None:
    try:
        for records in chunks:
            info.add_times(pop_wall_times(records))
            bar.advance(store.append(records))
            info.maybe_write()
    finally:
        close = getattr(chunks, "close", None)
        if close is not None:
            close()  # stop the backend's workers at once on Ctrl-C or an error


def run_specs(
    specs: Sequence[TrialSpec],
    out_dir: Path,
    backend: Backend,
    manifest: dict[str, Any],
    trial_fn: TrialFn | None = None,
    progress: bool = True,
    force: bool = False,
) -> tuple[list[Record], RunStats]:
    """Run the specs not yet in ``out_dir``'s store; return all their records, sorted.

    Each finished chunk is appended durably before the next is awaited, so killing the
    process loses only trials in flight; rerunning skips what is stored. ``manifest`` (the
    run's identity) goes into ``run.json`` with the provenance of
    :class:`~gutree.experiments.runinfo.RunInfo`. ``force`` replaces another run held by
    ``out_dir`` (:meth:`TrialStore.open`). Ctrl-C raises :class:`RunInterrupted`.
    """
    fn = trial_fn or default_trial_fn()
    store = TrialStore(out_dir)
    info = RunInfo(out_dir, manifest, specs)
    done = store.open(info.data, force=force)
    todo = [s for s in specs if s.key not in done]
    skipped = len(specs) - len(todo)
    label = str(manifest.get("kind", "trials"))
    start = time.perf_counter()
    bar = RunProgress(len(todo), enabled=progress, description=label, skipped=skipped)
    try:
        with bar:
            _consume(iter(backend.run(todo, TimedTrial(fn))), store, info, bar)
    except KeyboardInterrupt as exc:
        info.finish(bar.done, skipped, time.perf_counter() - start, interrupted=True)
        raise RunInterrupted(saved_count(store, specs), len(specs), Path(out_dir)) from exc
    seconds = time.perf_counter() - start
    info.finish(len(todo), skipped, seconds, interrupted=False)
    stats = RunStats(len(specs), skipped, len(todo), seconds)
    records = store.records([s.key for s in specs])
    write_tables(out_dir, records)
    return records, stats

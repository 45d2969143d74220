"""Run a list of trial specs on a backend into a store, with resume and progress."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gutree.experiments.backends import Backend
from gutree.experiments.progress import RunProgress
from gutree.experiments.spec import TrialSpec
from gutree.experiments.store import TrialStore, write_tables
from gutree.experiments.trial import Record, TrialFn, default_trial_fn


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
    process loses only trials in flight; rerunning skips what is stored. ``force``
    replaces another run held by ``out_dir`` (:meth:`TrialStore.open`).
    """
    fn = trial_fn or default_trial_fn()
    store = TrialStore(out_dir)
    done = store.open(manifest, force=force)
    todo = [s for s in specs if s.key not in done]
    start = time.perf_counter()
    with RunProgress(len(todo), enabled=progress) as bar:
        for records in backend.run(todo, fn):
            bar.advance(store.append(records))
    seconds = time.perf_counter() - start
    stats = RunStats(len(specs), len(specs) - len(todo), len(todo), seconds)
    records = store.records([s.key for s in specs])
    write_tables(out_dir, records)
    return records, stats

"""A progress bar for runs: trials done, rate and ETA (rich), off when not a TTY or quiet."""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import Any


class RunProgress:
    """Context manager showing ``done/total``, trials per second and the ETA.

    Parameters
    ----------
    total
        Trials to run in this invocation (skipped, already finished trials excluded).
    enabled
        Show the bar; it is also off when stderr is not a terminal.
    description
        Label in front of the bar.
    """

    def __init__(self, total: int, enabled: bool = True, description: str = "trials") -> None:
        self.total = total
        self.enabled = enabled and sys.stderr.isatty()
        self.description = description
        self.done = 0
        self._start = time.perf_counter()
        self._progress: Any = None
        self._task: Any = None

    def __enter__(self) -> RunProgress:
        self._start = time.perf_counter()
        if self.enabled:
            from rich.console import Console
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            self._progress = Progress(
                TextColumn("{task.description}"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("{task.fields[rate]} trials/s"),
                TimeElapsedColumn(),
                TextColumn("ETA"),
                TimeRemainingColumn(),
                console=Console(stderr=True),
                transient=False,
            )
            self._progress.start()
            self._task = self._progress.add_task(self.description, total=self.total, rate="-")
        return self

    def advance(self, n: int) -> None:
        """Count ``n`` more finished trials."""
        self.done += n
        if self._progress is not None:
            self._progress.update(self._task, advance=n, rate=f"{self.rate:.2f}")

    @property
    def elapsed(self) -> float:
        """Seconds since the bar started."""
        return time.perf_counter() - self._start

    @property
    def rate(self) -> float:
        """Finished trials per second so far (0 before the first)."""
        elapsed = self.elapsed
        return self.done / elapsed if elapsed > 0 else 0.0

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self._progress is not None:
            self._progress.stop()

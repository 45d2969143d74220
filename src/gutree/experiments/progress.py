"""Progress of a run: a rich bar on a terminal, plain lines otherwise (logs, CI, pipes).

On a terminal the bar shows ``done/total``, trials per second and the ETA. When stderr is
not a terminal, one plain line is printed at the start, then about every
:data:`LINE_SECONDS` seconds or every :data:`LINE_FRACTION` of the trials to run
(whichever comes first), and one at the end::

    reproduce: 1200/3600 trials (33.3%), 2.95 trials/s, ETA 13m33s

``done`` and ``total`` count the whole run (trials already stored by an earlier
invocation included); the rate and the ETA are this invocation's.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from types import TracebackType
from typing import Any, TextIO

#: A plain progress line at least this often (seconds) while trials finish ...
LINE_SECONDS = 10.0
#: ... or whenever this fraction of the trials to run has finished since the last line.
LINE_FRACTION = 0.05

Clock = Callable[[], float]


def format_duration(seconds: float) -> str:
    """``"13m33s"``, ``"2h05m"``, ``"42s"``."""
    s = max(0, round(seconds))
    if s >= 3600:
        return f"{s // 3600}h{(s % 3600) // 60:02d}m"
    if s >= 60:
        return f"{s // 60}m{s % 60:02d}s"
    return f"{s}s"


class RunProgress:
    """Context manager reporting ``done/total``, trials per second and the ETA.

    Parameters
    ----------
    total
        Trials to run in this invocation (skipped, already finished trials excluded).
    enabled
        Report progress at all (``--quiet`` turns it off).
    description
        Label in front of the bar or line.
    skipped
        Trials already stored by an earlier invocation (counted as done in the lines).
    stream, clock
        Where plain lines go (default ``sys.stderr``) and the time source (default
        ``time.perf_counter``); tests pass their own.
    """

    def __init__(
        self,
        total: int,
        enabled: bool = True,
        description: str = "trials",
        skipped: int = 0,
        stream: TextIO | None = None,
        clock: Clock | None = None,
    ) -> None:
        self.total = total
        self.skipped = skipped
        self.stream = stream if stream is not None else sys.stderr
        self.clock = clock or time.perf_counter
        self.enabled = enabled
        self.bar = enabled and _isatty(self.stream)
        self.description = description
        self.done = 0
        self._start = self.clock()
        self._last_line = (self._start, 0)
        self._progress: Any = None
        self._task: Any = None

    def __enter__(self) -> RunProgress:
        self._start = self.clock()
        self._last_line = (self._start, 0)
        if self.bar:
            self._start_bar()
        elif self.enabled:
            self._line()
        return self

    def _start_bar(self) -> None:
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
            console=Console(file=self.stream),
            transient=False,
        )
        self._progress.start()
        self._task = self._progress.add_task(self.description, total=self.total, rate="-")

    def advance(self, n: int) -> None:
        """Count ``n`` more finished trials."""
        self.done += n
        if self._progress is not None:
            self._progress.update(self._task, advance=n, rate=f"{self.rate:.2f}")
        elif self.enabled and self._line_due():
            self._line()

    def _line_due(self) -> bool:
        when, done = self._last_line
        step = max(1, int(self.total * LINE_FRACTION))
        return self.done - done >= step or self.clock() - when >= LINE_SECONDS

    def line(self) -> str:
        """The plain progress line of now."""
        done, total = self.skipped + self.done, self.skipped + self.total
        pct = 100.0 * done / total if total else 100.0
        text = f"{self.description}: {done}/{total} trials ({pct:.1f}%)"
        if self.done == 0:
            return text + f", {self.total} to run"
        rate = self.rate
        remaining = self.total - self.done
        eta = format_duration(remaining / rate) if rate > 0 else "-"
        return text + f", {rate:.2f} trials/s, ETA {eta}"

    def _line(self) -> None:
        self.stream.write(self.line() + "\n")
        self.stream.flush()
        self._last_line = (self.clock(), self.done)

    @property
    def elapsed(self) -> float:
        """Seconds since the run started."""
        return self.clock() - self._start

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
        elif self.enabled and exc_type is None and self._last_line[1] != self.done:
            self._line()


def _isatty(stream: TextIO) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False

"""Plain progress lines when stderr is not a terminal: at the start, every 5% or 10 s, at
the end; done/total over the whole run, this invocation's rate and ETA (a fake clock)."""

from __future__ import annotations

import io
import re

from gutree.experiments.progress import LINE_SECONDS, RunProgress, format_duration

LINE = re.compile(r"^sweep: (\d+)/(\d+) trials \(\d+\.\d%\), (\d+\.\d\d) trials/s, ETA (\S+)$")


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def _run(total: int, step_seconds: float, skipped: int = 0) -> list[str]:
    stream, clock = io.StringIO(), FakeClock()
    with RunProgress(total, True, "sweep", skipped, stream=stream, clock=clock) as bar:
        for _ in range(total):
            clock.now += step_seconds
            bar.advance(1)
    return stream.getvalue().splitlines()


def test_a_line_every_five_percent_when_trials_are_fast() -> None:
    lines = _run(200, 0.01)
    assert lines[0] == "sweep: 0/200 trials (0.0%), 200 to run"
    done = [int(LINE.match(x).group(1)) for x in lines[1:]]  # type: ignore[union-attr]
    assert done == list(range(10, 201, 10))  # 5% of 200
    last = LINE.match(lines[-1])
    assert last is not None and last.group(3) == "100.00" and last.group(4) == "0s"


def test_a_line_every_ten_seconds_when_trials_are_slow() -> None:
    lines = _run(1000, 3.0)[:6]
    done = [int(LINE.match(x).group(1)) for x in lines[1:]]  # type: ignore[union-attr]
    assert done == [4, 8, 12, 16, 20]  # 4 trials of 3 s >= LINE_SECONDS, long before 5%
    assert LINE_SECONDS == 10.0
    rate_eta = LINE.match(lines[1])
    assert rate_eta is not None
    assert rate_eta.group(3) == "0.33" and rate_eta.group(4) == "49m48s"  # 996 trials at 1/3 s


def test_trials_already_stored_count_as_done() -> None:
    lines = _run(20, 0.5, skipped=80)
    assert lines[0] == "sweep: 80/100 trials (80.0%), 20 to run"
    assert lines[-1].startswith("sweep: 100/100 trials (100.0%), 2.00 trials/s, ETA 0s")


def test_quiet_prints_nothing_and_no_trial_to_run_says_so() -> None:
    stream = io.StringIO()
    with RunProgress(10, False, "sweep", stream=stream, clock=FakeClock()) as bar:
        bar.advance(10)
    assert stream.getvalue() == ""
    assert _run(0, 1.0, skipped=5) == ["sweep: 5/5 trials (100.0%), 0 to run"]


def test_a_terminal_gets_the_bar_not_the_lines() -> None:
    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    stream = Tty()
    with RunProgress(4, True, "sweep", stream=stream) as bar:
        assert bar.bar
        bar.advance(4)
    assert "trials (" not in stream.getvalue()  # the rich bar, not the plain line
    assert "4/4" in stream.getvalue()


def test_format_duration() -> None:
    assert [format_duration(s) for s in (0, 42.4, 60, 813, 3600, 7530)] == [
        "0s", "42s", "1m00s", "13m33s", "1h00m", "2h05m",
    ]  # fmt: skip

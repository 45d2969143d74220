"""Run the experiments' CLI commands through the real entry point, ``gutree.cli.main.main``
(tests only); ``fake_trials`` selects the fake trial fixture through ``GUTREE_TRIAL_FN``."""

from __future__ import annotations

from pathlib import Path

import pytest

from gutree.cli.main import main

FAKE = "helpers.fake_trial:fake_trial_record"


def run_cli(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """Run ``gutree ARGS``; return (exit status, stdout, stderr)."""
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.fixture
def fake_trials(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GUTREE_TRIAL_FN", FAKE)


def assert_one_line_error(code: int, err: str, *needles: str) -> None:
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])


def real_run(out: Path, policies: str, capsys: pytest.CaptureFixture[str]) -> None:
    """A sweep of the real simulator into ``out``: 5 v 4, ``policies``, 2 trials, seed 8
    (the caller removes ``GUTREE_TRIAL_FN``)."""
    grid = ["--explorers", "5", "--aliens", "4", "--policies", policies]
    args = ["sweep", *grid, "--trials", "2", "--seed", "8", "--workers", "1", "--out", str(out)]
    code, _, err = run_cli([*args, "--quiet"], capsys)
    assert code == 0, err

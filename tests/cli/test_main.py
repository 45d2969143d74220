"""The ``gutree`` entry point: every command registered, one-line errors, no traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from gutree.cli.main import app, main

COMMANDS = {
    "solve",
    "decide",
    "landscape",
    "simulate",
    "sweep",
    "reproduce",
    "calibrate",
    "report",
    "replay",
    "policies",
}


def test_every_command_is_registered() -> None:
    names = {c.name for c in app.registered_commands}
    assert names == COMMANDS


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["solve", "[[1,2],[3"], "payoffs: not a JSON matrix"),
        (["solve", "[[1,2]]", "--method", "simplex"], "--method: must be one of"),
        (["decide", "/no/such/summary.json"], "SUMMARY: no such file /no/such/summary.json"),
        (["landscape"], "--out"),
        (["simulate", "--explorers", "0"], "--explorers: must be an integer in [1, 5000], got 0"),
        (["reproduce", "--trials", "ten"], "--trials"),
        (["nosuch"], "No such command"),
    ],
)
def test_bad_input_is_one_line(
    args: list[str], needle: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(args)
    err = capsys.readouterr().err
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and needle in lines[0], err


def test_console_entry_point_in_a_process(tmp_path: Path) -> None:
    bad = subprocess.run(
        [sys.executable, "-m", "gutree.cli.main", "solve", "[[1,"],
        capture_output=True, text=True, cwd=tmp_path, check=False,
    )  # fmt: skip
    assert bad.returncode == 2
    assert bad.stderr.startswith("error: payoffs") and "Traceback" not in bad.stderr
    good = subprocess.run(
        [sys.executable, "-m", "gutree.cli.main", "solve", "[[3,-1],[-2,4]]", "--json"],
        capture_output=True, text=True, cwd=tmp_path, check=True,
    )  # fmt: skip
    assert '"value": 1.0' in good.stdout

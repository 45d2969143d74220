"""Ctrl-C (SIGINT to the process group, as a terminal sends it) in the middle of a sweep run
with stderr not a terminal: progress lines in the log, exit 130, the resume hint with the
exact count saved, no traceback; rerunning the same command finishes every trial once."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gutree.experiments.store import LOG_NAME, read_log
from helpers.fake_trial import fake_env as _env

#: A shell started in the background ignores SIGINT, and a child inherits that; a terminal
#: user's gutree does not, so the subprocess restores Python's default handler first.
ENTRY = (
    "import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
    "from gutree.cli.main import main; sys.exit(main(sys.argv[1:]))"
)
TOTAL = 2 * 2 * 12


def _cmd(out: Path) -> list[str]:
    grid = ["--explorers", "20,25", "--aliens", "25", "--policies", "gut-fc,gut-nc"]
    return [sys.executable, "-c", ENTRY, "sweep", *grid, "--trials", "12", "--seed", "5",
            "--workers", "2", "--out", str(out)]  # fmt: skip


@pytest.mark.slow
def test_ctrl_c_prints_the_resume_hint_and_the_rerun_finishes(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = subprocess.Popen(
        _cmd(out), env=_env("0.05"), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True, start_new_session=True,
    )  # fmt: skip
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and proc.poll() is None:
        if (out / LOG_NAME).exists() and len(read_log(out / LOG_NAME)) >= 8:
            break
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr and stdout == ""
    lines = stderr.strip().splitlines()
    hint = re.fullmatch(
        rf"(\d+)/(\d+) trials saved in {re.escape(str(out))}; rerun the same command to resume",
        lines[-1],
    )
    assert hint is not None, lines[-1]
    saved = len(read_log(out / LOG_NAME))
    assert int(hint.group(1)) == saved and 8 <= saved < TOTAL
    assert int(hint.group(2)) == TOTAL
    assert lines[0] == f"sweep: 0/{TOTAL} trials (0.0%), {TOTAL} to run"  # not a terminal
    assert any(re.match(rf"sweep: \d+/{TOTAL} trials .* trials/s, ETA ", x) for x in lines)
    run = json.loads((out / "run.json").read_text())
    assert run["invocations"][-1]["interrupted"] is True

    again = subprocess.run(_cmd(out), env=_env("0"), capture_output=True, text=True, timeout=120)
    assert again.returncode == 0, again.stderr
    assert f"{TOTAL - saved} trials run" in again.stdout
    keys = [(r["cell"], r["trial"]) for r in read_log(out / LOG_NAME)]
    assert len(keys) == len(set(keys)) == TOTAL
    run = json.loads((out / "run.json").read_text())
    assert [i["interrupted"] for i in run["invocations"]] == [True, False]
    timed = {(c, int(t)) for c, trials in run["trial_wall_time_s"].items() for t in trials}
    assert timed == set(keys)  # every stored trial has its wall time, also those before ^C

"""SIGKILL in the middle, rerun: every trial exactly once, records equal an uninterrupted run."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gutree.experiments.store import LOG_NAME, load_records, read_log
from helpers import TESTS
from helpers.fake_trial import fake_env as _env
from helpers.kill_run import CELLS, TRIALS


def _children(pid: int) -> list[int]:
    """Pids of the live processes whose parent is ``pid`` (Linux /proc)."""
    kids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            kids.append(int(stat.parent.name))
    return kids


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _cmd(out: Path, workers: int) -> list[str]:
    return [sys.executable, str(TESTS / "helpers" / "kill_run.py"), str(out), str(workers)]


@pytest.mark.slow
def test_sigkill_then_resume(tmp_path: Path) -> None:
    total = len(CELLS) * TRIALS
    killed = tmp_path / "killed"
    proc = subprocess.Popen(_cmd(killed, 2), env=_env("0.05"))
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if (killed / LOG_NAME).exists() and len(read_log(killed / LOG_NAME)) >= 8:
            break
        time.sleep(0.02)
    workers = _children(proc.pid)
    assert workers, "the run must have started its worker processes"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    # the orphaned pool workers notice and exit (none lingers holding the run's pipes)
    deadline = time.monotonic() + 10
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(_alive(w) for w in workers)
    partial = len(read_log(killed / LOG_NAME))
    assert 8 <= partial < total, "the kill must land in the middle of the run"
    assert not (killed / "trials.parquet").exists()

    subprocess.run(_cmd(killed, 2), env=_env("0"), check=True)
    clean = tmp_path / "clean"
    subprocess.run(_cmd(clean, 1), env=_env("0"), check=True)

    log = read_log(killed / LOG_NAME)
    keys = [(r["cell"], r["trial"]) for r in log]
    assert len(keys) == len(set(keys)) == total
    assert load_records(killed) == load_records(clean)

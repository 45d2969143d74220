"""One writer per run directory: a second ``gutree sweep`` / ``reproduce`` on the same
``--out`` is refused with one line naming the process that holds it, and a run killed
with SIGKILL leaves no lock behind (``gutree.experiments.store.RunLock``)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gutree.errors import ConfigError
from gutree.experiments.store import LOCK_NAME, LOG_NAME, RunLock, read_log
from helpers.fake_trial import fake_env as _env

GUTREE = [sys.executable, "-c", "import sys; from gutree.cli.main import main; sys.exit(main())"]
SWEEP = ["sweep", "--explorers", "5,6", "--aliens", "5", "--policies", "gut-fc,gut-nc",
         "--trials", "20", "--workers", "1", "--quiet", "--seed", "4"]  # fmt: skip


def _wait_for_trials(out: Path, n: int, proc: subprocess.Popen[str]) -> None:
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if (out / LOG_NAME).exists() and len(read_log(out / LOG_NAME)) >= n:
            return
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.02)
    raise AssertionError("the first run never stored a trial")


@pytest.mark.slow
@pytest.mark.parametrize("command", ["sweep", "reproduce"])
def test_a_second_writer_is_refused_and_a_killed_one_leaves_no_lock(
    tmp_path: Path, command: str
) -> None:
    out = tmp_path / "run"
    args = SWEEP if command == "sweep" else ["reproduce", "--quick", "--workers", "1", "--quiet"]
    first = subprocess.Popen(
        [*GUTREE, *args, "--out", str(out)], env=_env("0.2"), text=True,
        stdout=subprocess.PIPE, stderr=subprocess.PIPE,
    )  # fmt: skip
    try:
        _wait_for_trials(out, 1, first)
        second = subprocess.run([*GUTREE, *args, "--out", str(out)], env=_env("0"),
                                capture_output=True, text=True, timeout=120)  # fmt: skip
        assert second.returncode == 2
        lines = second.stderr.strip().splitlines()
        assert len(lines) == 1, second.stderr
        assert lines[0].startswith(f"error: --out: {out} is being written by process {first.pid}")
        assert "Traceback" not in second.stderr
        held = len(read_log(out / LOG_NAME))
        assert first.poll() is None, "the first run goes on"
    finally:
        first.send_signal(signal.SIGKILL)
        first.communicate()
    log = read_log(out / LOG_NAME)
    assert len({(r["cell"], r["trial"]) for r in log}) == len(log) >= held  # one writer
    # killed: the kernel dropped the lock at once
    with RunLock(out):
        pass
    if command == "sweep":  # and the next run resumes and finishes
        third = subprocess.run([*GUTREE, *args, "--out", str(out)], env=_env("0"),
                               capture_output=True, text=True, timeout=300)  # fmt: skip
        assert third.returncode == 0, third.stderr
        keys = [(r["cell"], r["trial"]) for r in read_log(out / LOG_NAME)]
        assert len(keys) == len(set(keys)) == 80
    assert (out / LOCK_NAME).read_text() == ""  # unlocked: it names nobody


def test_the_lock_names_its_holder_and_is_free_after_the_block(tmp_path: Path) -> None:
    with RunLock(tmp_path / "d"):
        note = json.loads((tmp_path / "d" / LOCK_NAME).read_text())
        assert note["pid"] == os.getpid()
        with pytest.raises(
            ConfigError, match=rf"--out: .* is being written by process {os.getpid()}"
        ):
            RunLock(tmp_path / "d").__enter__()
    with RunLock(tmp_path / "d"):  # released: taken again
        pass

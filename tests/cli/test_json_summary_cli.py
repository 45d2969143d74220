"""``sweep --json`` and ``reproduce --json``: one JSON summary on stdout (cells, trials done,
wall time, every path written); progress, if any, stays on stderr."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gutree.experiments.grids import paper_cells
from helpers.cli import fake_trials, run_cli  # noqa: F401

pytestmark = pytest.mark.usefixtures("fake_trials")

SWEEP = ["sweep", "--explorers", "20,25", "--aliens", "30", "--policies", "gut-fc",
         "--trials", "3", "--seed", "2", "--workers", "1"]  # fmt: skip


def _check_files(summary: dict[str, object], out: Path) -> set[str]:
    files = [Path(str(f)) for f in summary["files"]]  # type: ignore[attr-defined]
    assert files and all(f.is_file() for f in files)
    assert all(f.is_relative_to(out) for f in files)
    return {f.relative_to(out).as_posix() for f in files}


def test_sweep_json_summary(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "s"
    code, stdout, err = run_cli([*SWEEP, "--out", str(out), "--json"], capsys)
    assert code == 0, err
    summary = json.loads(stdout)  # stdout is the JSON document only
    assert summary["kind"] == "sweep" and summary["out_dir"] == str(out)
    assert summary["cells"] == [
        "sweep/20v30/gut-fc/self/complete/m0",
        "sweep/25v30/gut-fc/self/complete/m0",
    ]
    assert summary["trials_per_cell"] == 3
    assert summary["trials"] == {"total": 6, "done": 6, "ran": 6, "skipped": 0}
    assert summary["wall_time_s"] >= summary["trial_seconds"] >= 0
    written = _check_files(summary, out)
    for name in ("run.json", "trials.jsonl", "trials.parquet", "trials.csv", "report.md",
                 "report.html", "tables/cells.csv", "figures/sweep_avg_hp.png"):  # fmt: skip
        assert name in written, name
    assert err.startswith("sweep: 0/6 trials")  # progress on stderr (not a terminal)

    code, stdout, _ = run_cli([*SWEEP, "--out", str(out), "--json", "--quiet"], capsys)
    again = json.loads(stdout)
    assert code == 0 and again["trials"] == {"total": 6, "done": 6, "ran": 0, "skipped": 6}


@pytest.mark.slow
def test_reproduce_json_summary(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "r"
    args = ["reproduce", "--trials", "1", "--seed", "3", "--workers", "1", "--out", str(out)]
    code, stdout, err = run_cli([*args, "--json", "--quiet"], capsys)
    assert code == 0, err
    summary = json.loads(stdout)
    cells = [c.cell_id for c in paper_cells(True)]
    assert summary["kind"] == "reproduce" and summary["cells"] == cells
    assert summary["trials"] == {"total": len(cells), "done": len(cells), "ran": len(cells),
                                 "skipped": 0}  # fmt: skip
    written = _check_files(summary, out)
    assert {"run.json", "report.html", "tables/system_utility.csv"} <= written

"""``gutree sweep``: any grid, records with the grid's columns, one-line errors."""

from __future__ import annotations

from pathlib import Path

import pyarrow.parquet as pq
import pytest

from helpers.cli import assert_one_line_error, fake_trials, run_cli  # noqa: F401

pytestmark = pytest.mark.usefixtures("fake_trials")


def test_sweep_grid_records(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "sweep"
    code, stdout, err = run_cli(
        [
            "sweep",
            "--explorers",
            "15,20,25",
            "--aliens",
            "30",
            "--policies",
            "gut-fc,gut-nc,qmix-greedy",
            "--alien-policy",
            "self",
            "--info",
            "complete",
            "--mountains",
            "0",
            "--trials",
            "3",
            "--out",
            str(out),
            "--workers",
            "2",
            "--quiet",
        ],
        capsys,
    )
    assert code == 0, err
    assert "27 trials run" in stdout
    rows = pq.read_table(out / "trials.parquet").to_pylist()
    assert len(rows) == 27
    assert {(r["explorers"], r["policy"]) for r in rows} == {
        (e, p) for e in (15, 20, 25) for p in ("gut-fc", "gut-nc", "qmix-greedy")
    }
    assert all(r["aliens"] == 30 and r["info"] == "complete" for r in rows)
    cells = (out / "tables" / "cells.md").read_text()
    assert cells.count("sweep/") == 9 and "[" in cells  # intervals shown
    assert (out / "report.html").is_file()


def test_sweep_config_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "grid.yaml"
    cfg.write_text("explorers: [20]\naliens: [25, 30]\npolicies: [gut-fc]\ntrials: 2\nseed: 8\n")
    code, stdout, err = run_cli(
        ["sweep", "--config", str(cfg), "--out", str(tmp_path / "o"), "--workers", "1", "--quiet"],
        capsys,
    )
    assert code == 0, err
    assert "4 trials run" in stdout


@pytest.mark.parametrize(
    ("args", "needles"),
    [
        (
            ["--explorers", "15,x", "--aliens", "30", "--policies", "gut-fc"],
            ("--explorers", "integers"),
        ),
        (
            ["--explorers", "0", "--aliens", "30", "--policies", "gut-fc"],
            ("--explorers", "[1, 5000]"),
        ),
        (
            ["--explorers", "20", "--aliens", "30", "--policies", "gut-xx"],
            ("error: --policies: must be one of", "gut-fc", "gut-xx"),
        ),
        (
            ["--explorers", "20", "--aliens", "30", "--policies", "gut-fc", "--info", "psychic"],
            ("error: --info: must be one of", "complete", "psychic"),
        ),
        (
            ["--explorers", "20", "--aliens", "30", "--policies", "gut-fc", "--alien-policy", "x"],
            ("error: --alien-policy: must be one of", "self", "'x'"),
        ),
        (["--explorers", "20", "--aliens", "30"], ("--policies", "required")),
        (["--aliens", "30", "--policies", "gut-fc"], ("--explorers", "required")),
        (
            ["--explorers", "20,20", "--aliens", "30", "--policies", "gut-fc"],
            ("explorers", "duplicate"),
        ),
        (
            ["--explorers", "20", "--aliens", "30", "--policies", "gut-fc", "--mountains", "-1"],
            ("--mountains",),
        ),
    ],
)
def test_sweep_bad_input(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    args: list[str],
    needles: tuple[str, ...],
) -> None:
    code, _, err = run_cli(["sweep", *args, "--trials", "1", "--out", str(tmp_path / "o")], capsys)
    assert_one_line_error(code, err, *needles)


def test_an_unknown_name_from_the_config_file_names_its_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cfg = tmp_path / "sweep.yaml"
    cfg.write_text("explorers: [20]\naliens: [30]\npolicies: [gut-fc, gut-xx]\n")
    code, _, err = run_cli(
        ["sweep", "--config", str(cfg), "--trials", "1", "--out", str(tmp_path / "o")], capsys
    )
    assert_one_line_error(code, err, "error: config key policies: must be one of", "'gut-xx'")

"""``gutree report DIR`` (also on a partial run) and ``gutree replay DIR --cell --trial``.

The fake trial fixture (``GUTREE_TRIAL_FN``) makes the runs fast; one test replays and
renders a trial of the real simulator.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gutree.experiments.store import LOG_NAME, read_log
from helpers.cli import assert_one_line_error, fake_trials, real_run, run_cli  # noqa: F401

pytestmark = pytest.mark.usefixtures("fake_trials")

CELL = "sweep/20v25/gut-fc/self/complete/m0"
TOTAL = 2 * 2 * 4


def _sweep(out: Path, capsys: pytest.CaptureFixture[str], *extra: str) -> None:
    grid = ["--explorers", "20,25", "--aliens", "25", "--policies", "gut-fc,gut-nc"]
    args = ["sweep", *grid, "--trials", "4", "--seed", "3", "--workers", "1", "--out", str(out)]
    args.append("--quiet")
    code, _, err = run_cli([*args, *extra], capsys)
    assert code == 0, err


@pytest.fixture
def run_dir(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> Path:
    out = tmp_path / "run"
    _sweep(out, capsys)
    return out


def _cut_log(out: Path, keep: int) -> None:
    lines = (out / LOG_NAME).read_text().splitlines(keepends=True)
    (out / LOG_NAME).write_text("".join(lines[:keep]) + '{"cell": "torn')  # a torn tail too


def test_report_rebuilds_the_outputs_the_run_wrote(
    run_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = {n: (run_dir / "tables" / n).read_bytes() for n in ("cells.md", "cells.csv")}
    parquet = (run_dir / "trials.parquet").read_bytes()
    for name in ("tables", "figures"):
        for f in (run_dir / name).iterdir():
            f.unlink()
    (run_dir / "report.md").unlink()
    code, out, err = run_cli(["report", str(run_dir)], capsys)
    assert code == 0, err
    assert out.strip() == f"report of {TOTAL}/{TOTAL} trials: {run_dir / 'report.md'}"
    for name, data in before.items():
        assert (run_dir / "tables" / name).read_bytes() == data, name
    assert (run_dir / "trials.parquet").read_bytes() == parquet
    assert (run_dir / "figures" / "sweep_avg_hp.png").is_file()
    md = (run_dir / "report.md").read_text()
    assert "Partial run" not in md and "## Provenance" in md
    assert (run_dir / "report.html").is_file()


def test_report_on_a_partial_run(run_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (run_dir / "trials.parquet").unlink()  # as after a kill: only the log
    _cut_log(run_dir, 5)  # cell 1: trials 0-3, cell 2: trial 0
    code, out, err = run_cli(["report", str(run_dir), "--json"], capsys)
    assert code == 0, err
    summary = json.loads(out)
    assert (summary["trials_stored"], summary["trials_expected"], summary["partial"]) == (
        5, TOTAL, True,
    )  # fmt: skip
    assert all(Path(f).is_file() for f in summary["files"])
    md = (run_dir / "report.md").read_text()
    assert f"Partial run: 5 of {TOTAL} trials are stored" in md
    rows = [r for r in (run_dir / "tables" / "cells.md").read_text().splitlines() if "sweep/" in r]
    assert len(rows) == 2  # the two cells with a stored trial
    trials_col = [int(r.strip("|").split("|")[7]) for r in rows]
    assert sorted(trials_col) == [1, 4]
    assert len(read_log(run_dir / LOG_NAME)) == 5


@pytest.mark.parametrize(
    ("setup", "needles"),
    [
        ("missing", ("DIR:", "is not a directory")),
        ("empty", ("DIR:", "no run.json")),
        ("no-trials", ("DIR:", "no finished trial")),
    ],
)
def test_report_errors_are_one_line(
    run_dir: Path, capsys: pytest.CaptureFixture[str], setup: str, needles: tuple[str, ...]
) -> None:
    target = run_dir.parent / setup
    if setup == "empty":
        target.mkdir()
    if setup == "no-trials":
        target = run_dir
        (run_dir / LOG_NAME).write_text("")
    code, _, err = run_cli(["report", str(target)], capsys)
    assert_one_line_error(code, err, *needles)


def test_replay_reproduces_the_stored_record(
    run_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run_cli(["replay", str(run_dir), "--cell", CELL, "--trial", "2"], capsys)
    assert code == 0, err
    seed = next(
        r["seed"] for r in read_log(run_dir / LOG_NAME) if (r["cell"], r["trial"]) == (CELL, 2)
    )
    assert out.strip() == f"trial 2 of {CELL} (seed {seed}): the new record equals the stored one"


def test_replay_names_the_columns_that_differ(
    run_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    records = read_log(run_dir / LOG_NAME)
    target = next(r for r in records if (r["cell"], r["trial"]) == (CELL, 1))
    steps = target["steps"]
    target["steps"] = steps + 1
    (run_dir / LOG_NAME).write_text("".join(json.dumps(r) + "\n" for r in records))
    code, out, err = run_cli(["replay", str(run_dir), "--cell", CELL, "--trial", "1"], capsys)
    assert code == 1 and out == ""
    assert err.strip() == (
        f"error: trial 1 of {CELL} (seed {target['seed']}) differs from the stored record in: "
        f"steps (stored {steps + 1}, now {steps})"
    )


@pytest.mark.parametrize(
    ("args", "needles"),
    [
        (["--cell", "sweep/20v25/gut-fc/self/complete/m2", "--trial", "0"],
         ("--cell", "no cell", f"did you mean '{CELL}'")),
        (["--cell", "nothing-like-it", "--trial", "0"], ("--cell", "run.json")),
        (["--cell", CELL, "--trial", "4"], ("--trial", "no stored trial 4", "stored trials: 0-3")),
        (["--cell", CELL, "--trial", "-1"], ("--trial",)),
        (["--trial", "0"], ("--cell",)),
        (["--cell", CELL, "--trial", "0", "--render", "out.png"], ("--render", ".gif or .mp4")),
        (["--cell", CELL, "--trial", "0", "--render", "/no/such/dir/out.gif"],
         ("--render", "does not exist")),
    ],
)  # fmt: skip
def test_replay_bad_input_is_one_line(
    run_dir: Path, capsys: pytest.CaptureFixture[str], args: list[str], needles: tuple[str, ...]
) -> None:
    code, _, err = run_cli(["replay", str(run_dir), *args], capsys)
    assert_one_line_error(code, err, *needles)


@pytest.mark.slow
def test_replay_renders_a_real_trial_that_equals_its_record(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("GUTREE_TRIAL_FN", raising=False)  # the real simulator
    out = tmp_path / "real"
    real_run(out, "gut-nc", capsys)
    gif = tmp_path / "replay.gif"
    cell = "sweep/5v4/gut-nc/self/complete/m0"
    code, stdout, err = run_cli(
        ["replay", str(out), "--cell", cell, "--trial", "1", "--render", str(gif)], capsys
    )
    assert code == 0, err
    assert "the new record equals the stored one" in stdout
    assert f"replay written to {gif}" in stdout
    assert gif.read_bytes()[:6] in (b"GIF89a", b"GIF87a")


def test_a_corrupt_run_json_is_one_line(run_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (run_dir / "run.json").write_text("{not json")
    for args in (
        ["report", str(run_dir)],
        ["replay", str(run_dir), "--cell", CELL, "--trial", "0"],
    ):
        code, _, err = run_cli(args, capsys)
        assert_one_line_error(code, err, "run.json", "not a valid run.json")

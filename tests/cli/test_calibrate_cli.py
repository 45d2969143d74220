"""``gutree calibrate``: bad inputs (one ``error:`` line, exit 2, no trial), a tiny fit and
an evaluation with the fake trials, the outputs, and the module entry point."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import pytest

from gutree.experiments.spec import TrialSpec
from helpers.cli import fake_trials, run_cli  # noqa: F401

TINY = ["calibrate", "--trials", "2", "--workers", "1", "--quiet", "--world", "explore_v0"]
MAX_SEED = 2**63 - 1

BAD: dict[str, tuple[list[str], str, dict[str, str]]] = {
    "unknown decision model": (
        [*TINY, "--decision-model", "authors"],
        "--decision-model: must be one of ('paper', 'authors-code'), got 'authors'",
        {},
    ),
    "unknown scale": (
        [*TINY, "--evaluate", "speed=2"],
        "--evaluate: unknown scale speed; known: map_scale, step_length, attack_period",
        {},
    ),
    "scale out of bounds": (
        [*TINY, "--evaluate", "map_scale=2"],
        "--evaluate: map_scale must be a number in [0.5, 1.5], got 2",
        {},
    ),
    "integer scale not an integer": (
        [*TINY, "--evaluate", "attack_period=7.5"],
        "--evaluate: attack_period must be an integer in [2, 24], got 7.5",
        {},
    ),
    "not name=value": (
        [*TINY, "--evaluate", "0.7,0.075,8"],
        "--evaluate: must be comma-separated name=value items, got '0.7,0.075,8'",
        {},
    ),
    "budget with evaluate": (
        [*TINY, "--evaluate", "map_scale=1", "--budget", "3"],
        "--budget: only a fit uses a budget, not --evaluate",
        {},
    ),
    "start with evaluate": (
        [*TINY, "--evaluate", "map_scale=1", "--start", "map_scale=0.8"],
        "--start: only a fit starts somewhere, not --evaluate",
        {},
    ),
    "start out of bounds": (
        [*TINY, "--budget", "1", "--start", "map_scale=2"],
        "--start: map_scale must be a number in [0.5, 1.5], got 2",
        {},
    ),
    "scan with evaluate": (
        [*TINY, "--scan", "2", "--evaluate", "map_scale=1"],
        "--evaluate: a scan evaluates the whole box, not with --scan",
        {},
    ),
    "scan with budget": (
        [*TINY, "--scan", "2", "--budget", "3"],
        "--budget: a scan evaluates the whole box, not with --scan",
        {},
    ),
    "scan with start": (
        [*TINY, "--scan", "2", "--start", "map_scale=0.8"],
        "--start: a scan evaluates the whole box, not with --scan",
        {},
    ),
    "scan of one point a scale": (
        [*TINY, "--scan", "1"],
        "--scan: points per continuous scale must be an integer in [2, 12], got 1",
        {},
    ),
    "scan too fine": (
        [*TINY, "--scan", "13"],
        "--scan: points per continuous scale must be an integer in [2, 12], got 13",
        {},
    ),
    "negative seed": (
        [*TINY, "--seed", "-1"],
        f"--seed: must be an integer in [0, {MAX_SEED}], got -1",
        {},
    ),
    "out is a regular file": (
        [*TINY, "--budget", "1", "--out", "afile"],
        "--out: afile exists and is not a directory",
        {"afile": ""},
    ),
    "out under a regular file": (
        [*TINY, "--budget", "1", "--out", "afile/fit"],
        "--out: cannot create directory afile/fit: afile is not a directory",
        {"afile": ""},
    ),
    "set an unknown field": (
        [*TINY, "--evaluate", "step_length=0.1", "--set", "alien_guardd=false"],
        "ExploreConfig: unknown key(s) ['alien_guardd']; allowed keys are",
        {},
    ),
    "set a bad value": (
        [*TINY, "--evaluate", "step_length=0.1", "--set", "body_passes=-2"],
        "ExploreConfig.body_passes: must be an integer in [0, 64]",
        {},
    ),
    "set a free scale": (
        [*TINY, "--evaluate", "step_length=0.1", "--set", "step_length=0.2"],
        "--set: step_length is a free scale of explore_v0; give it with --evaluate",
        {},
    ),
    "set not field=value": (
        [*TINY, "--evaluate", "step_length=0.1", "--set", "alien_guard"],
        "--set: must be comma-separated field=value items, got 'alien_guard'",
        {},
    ),
    "zero trials": (
        ["calibrate", "--trials", "0"],
        "Invalid value for '--trials': Input should be greater than or equal to 1",
        {},
    ),
    "zero budget": (
        ["calibrate", "--budget", "0"],
        "Invalid value for '--budget': Input should be greater than or equal to 1",
        {},
    ),
    "zero workers": (
        ["calibrate", "--workers", "0"],
        "Invalid value for '--workers': Input should be greater than or equal to 1",
        {},
    ),
}


def _no_trial(spec: TrialSpec) -> dict[str, object]:
    raise AssertionError(f"a trial ran before the bad input was refused: {spec.key}")


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input_is_one_error_line_and_exit_2(
    name: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    argv, message, files = BAD[name]
    monkeypatch.chdir(tmp_path)
    for file, content in files.items():
        (tmp_path / file).write_text(content)
    monkeypatch.setattr(
        "gutree.experiments.calibration.evaluate.default_trial_fn", lambda: _no_trial
    )
    code, _, err = run_cli(argv, capsys)
    assert err.startswith(f"error: {message}") and err.count("\n") == 1
    assert code == 2


@pytest.mark.usefixtures("fake_trials")
def test_a_tiny_fit_prints_the_table_and_writes_its_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "fit"
    code, stdout, err = run_cli([*TINY, "--budget", "3", "--seed", "4", "--out", str(out)], capsys)
    assert code == 0, err
    lines = stdout.splitlines()
    assert lines[0].startswith("calibrate (fit): explore_v0, 25v25")
    assert "3 of 3 evaluations" in lines[0]
    assert lines[1].startswith("scales: map_scale=")
    assert sum(1 for line in lines if line.startswith(("gut-fc ", "qmix-greedy ", "gut-nc "))) == 18
    objective = next(line for line in lines if line.startswith("objective "))
    assert "over 18 of 18 statistics" in objective
    assert lines[-1].startswith("orders a trial (attack + defend; not in the count): gut-fc ")
    directions = [line for line in lines if line.startswith("direction: ")]
    assert [d.split(":")[1].strip() for d in directions] == [
        "gut-fc - qmix-greedy explorers_lost", "gut-fc - qmix-greedy aliens_killed",
        "gut-fc - gut-nc explorers_lost", "gut-fc - gut-nc aliens_killed",
    ]  # fmt: skip
    data = json.loads((out / "calibration.json").read_text())
    assert data["mode"] == "fit" and data["seed"] == 4 and data["budget"] == 3
    assert len(data["evaluations"]) == 3 and data["terms"] == 18
    with (out / "fit.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 18 and rows[0]["policy"] == "gut-fc" and rows[0]["statistic"] == "win_rate"
    assert rows[5]["statistic"] == "attack_share" and math.isfinite(float(rows[5]["z"]))
    with (out / "evaluations.csv").open() as handle:
        evals = list(csv.DictReader(handle))
    assert [e["index"] for e in evals] == ["1", "2", "3"]
    assert min(float(e["objective"]) for e in evals) == pytest.approx(data["objective"])


@pytest.mark.usefixtures("fake_trials")
def test_a_fit_starts_where_start_says(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # a frozen fit is rerun from the values it started from, not from today's defaults
    out = tmp_path / "fit"
    start = "map_scale=0.9,step_length=0.1,attack_period=7"  # 7: not on the grid
    argv = [*TINY, "--budget", "2", "--out", str(out), "--start", start]
    code, _, err = run_cli(argv, capsys)
    assert code == 0, err
    with (out / "evaluations.csv").open() as handle:
        first = next(csv.DictReader(handle))
    assert (float(first["map_scale"]), float(first["step_length"])) == (0.9, 0.1)
    assert int(first["attack_period"]) == 7  # the start's integer scale is screened first
    code, _, err = run_cli([*TINY, "--budget", "2", "--out", str(tmp_path / "d")], capsys)
    with (tmp_path / "d" / "evaluations.csv").open() as handle:
        default_first = next(csv.DictReader(handle))
    assert float(default_first["step_length"]) != 0.1  # without --start: today's defaults


@pytest.mark.usefixtures("fake_trials")
def test_evaluate_json_is_the_same_table_twice(capsys: pytest.CaptureFixture[str]) -> None:
    argv = [*TINY, "--evaluate", "step_length=0.08,attack_period=6", "--json"]
    code, stdout, err = run_cli(argv, capsys)
    assert code == 0, err
    data = json.loads(stdout)
    assert data["mode"] == "evaluate" and data["budget"] is None
    assert data["scales"] == {"map_scale": 0.7, "step_length": 0.08, "attack_period": 6}
    assert len(data["rows"]) == 18
    assert json.loads(run_cli(argv, capsys)[1]) == data


@pytest.mark.usefixtures("fake_trials")
def test_the_module_entry_point_runs_the_command(capsys: pytest.CaptureFixture[str]) -> None:
    from gutree.experiments.calibrate import main

    assert main([*TINY[1:], "--evaluate", "map_scale=0.7"]) == 0
    assert capsys.readouterr().out.startswith("calibrate (evaluate): explore_v0, 25v25")


@pytest.mark.usefixtures("fake_trials")
def test_a_scan_covers_the_box_and_its_points_are_evaluations(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "scan"
    code, stdout, err = run_cli([*TINY, "--scan", "2", "--seed", "4", "--out", str(out)], capsys)
    assert code == 0, err
    lines = stdout.splitlines()
    # explore_v0: map_scale and step_length at their two bounds, attack_period's grid of 5
    assert lines[0].startswith("calibrate (scan): explore_v0")
    assert "20 points (map_scale 2 x step_length 2 x attack_period 5)" in lines[0]
    assert sum(1 for line in lines if line.startswith(("gut-fc ", "qmix-greedy ", "gut-nc "))) == 18
    assert lines[-3].endswith("(|z| <= 2 at one point or another)")
    assert lines[-2].startswith("most agreeing: point ")
    assert lines[-1].startswith("least objective: point ")
    with (out / "scan.csv").open() as handle:
        points = list(csv.DictReader(handle))
    assert len(points) == 20
    assert {(p["map_scale"], p["step_length"]) for p in points} == {
        (m, s) for m in ("0.5", "1.5") for s in ("0.03", "0.2")
    }
    assert sorted({int(p["attack_period"]) for p in points}) == [4, 6, 8, 12, 16]
    with (out / "scan_reach.csv").open() as handle:
        reach = list(csv.DictReader(handle))
    assert len(reach) == 18
    for r in reach:  # the best |z| of a statistic is its smallest over the points
        key = f"z_{r['policy']}_{r['statistic']}".replace("-", "_")
        assert float(r["best_abs_z"]) == min(abs(float(p[key])) for p in points)
        ours = [float(p[key.replace("z_", "ours_", 1)]) for p in points]
        assert (float(r["ours_low"]), float(r["ours_high"])) == (min(ours), max(ours))
    # a scan point's table is the table --evaluate gives at the same values
    p = points[7]
    values = ",".join(f"{k}={p[k]}" for k in ("map_scale", "step_length", "attack_period"))
    code, stdout, err = run_cli([*TINY, "--seed", "4", "--evaluate", values, "--json"], capsys)
    assert code == 0, err
    assert json.loads(stdout)["objective"] == pytest.approx(float(p["objective"]), rel=1e-12)


@pytest.mark.usefixtures("fake_trials")
def test_set_changes_the_world_the_trials_are_played_in(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    seen: list[dict[str, object]] = []
    from gutree.experiments.calibration import evaluate

    fake = evaluate.default_trial_fn()

    def spy(spec: TrialSpec) -> dict[str, object]:
        seen.append(dict(spec.overrides))
        return fake(spec)

    monkeypatch.setattr(evaluate, "default_trial_fn", lambda: spy)
    argv = [
        *TINY,
        "--evaluate",
        "step_length=0.1",
        "--set",
        "needs_events=true,disengage=survivors",
    ]
    code, _, err = run_cli(argv, capsys)
    assert code == 0, err
    assert seen and all(o["needs_events"] is True and o["disengage"] == "survivors" for o in seen)

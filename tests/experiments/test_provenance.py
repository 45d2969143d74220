"""run.json provenance: version, commit and dirty flag (or "not a git checkout"), package
versions, Python and platform, full cell configs, timestamps, per-trial wall times kept out
of the records (twin runs stay byte-identical), and the report's footer."""

from __future__ import annotations

import datetime as dt
import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

import gutree
from gutree.cli.main import main
from gutree.domain.explore import ExploreConfig
from gutree.experiments.backends import LocalBackend
from gutree.experiments.grids import sweep_cells
from gutree.experiments.provenance import (
    RESULT_PACKAGES,
    SAME_NEEDS,
    describe,
    environment,
    git_state,
    package_version,
)
from gutree.experiments.sweep import sweep
from gutree.needs.config import NeedsConfig
from helpers.fake_trial import fake_trial_record

CELLS = sweep_cells([20, 25], [25], ["gut-fc", "qmix-greedy"])


def _sweep(out: Path, trials: int = 3) -> None:
    sweep(CELLS, out, trials, seed=7, backend=LocalBackend(workers=1),
          trial_fn=fake_trial_record, progress=False)  # fmt: skip


def _git(cwd: Path, *args: str) -> str:
    cmd = ["git", "-c", "user.name=t", "-c", "user.email=t@t", *args]
    return subprocess.run(cmd, cwd=cwd, check=True, capture_output=True, text=True).stdout


def test_git_state_of_a_checkout_clean_then_dirty(tmp_path: Path) -> None:
    pkg = tmp_path / "src" / "pkg"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("x = 1\n")
    _git(tmp_path, "init", "-q")
    _git(tmp_path, "add", ".")
    _git(tmp_path, "commit", "-q", "-m", "one")
    head = _git(tmp_path, "rev-parse", "HEAD").strip()
    assert git_state(pkg) == {"commit": head, "dirty": False}
    (pkg / "__init__.py").write_text("x = 2\n")
    assert git_state(pkg) == {"commit": head, "dirty": True}


def test_not_a_git_checkout_is_said_not_guessed(tmp_path: Path) -> None:
    (tmp_path / "__init__.py").write_text("")
    assert git_state(tmp_path) == {"commit": None, "dirty": None, "git": "not a git checkout"}
    # an untracked copy inside some other repository is not that repository's commit
    _git(tmp_path, "init", "-q")
    assert git_state(tmp_path)["commit"] is None
    assert git_state(tmp_path / "missing")["git"] == "not a git checkout"


def test_environment_names_every_result_shaping_package() -> None:
    env = environment()
    assert env["gutree"]["version"] == gutree.__version__
    assert set(env["packages"]) == set(RESULT_PACKAGES) == {
        "numpy", "numba", "scipy", "highspy", "pettingzoo",
    }  # fmt: skip
    assert env["packages"]["numpy"] == np.__version__
    assert package_version("no-such-package-gutree") is None
    assert env["python"].count(".") == 2 and env["platform"]


def test_describe_is_json_ready_and_complete() -> None:
    needs = NeedsConfig()
    assert describe(needs) == json.loads(json.dumps(needs.to_dict()))
    assert describe(float("inf")) == "inf" and describe(np.arange(3)) == [0, 1, 2]
    assert ExploreConfig.from_dict(describe(ExploreConfig())) == ExploreConfig()


def test_run_json_records_configs_times_and_wall_time_per_trial(tmp_path: Path) -> None:
    out = tmp_path / "run"
    _sweep(out)
    run = json.loads((out / "run.json").read_text())
    assert (run["kind"], run["root_seed"], run["trials"]) == ("sweep", 7, 3)
    assert run["environment"]["gutree"]["version"] == gutree.__version__
    start = dt.datetime.fromisoformat(run["started_at"])
    end = dt.datetime.fromisoformat(run["ended_at"])
    assert start <= end and start.tzinfo is not None
    assert set(run["configs"]) == {c.cell_id for c in CELLS}
    for cell in CELLS:
        config = run["configs"][cell.cell_id]
        world = ExploreConfig.from_dict(config["explore"])
        assert (world.n_explorers, world.n_aliens) == (cell.explorers, cell.aliens)
        assert config["explore"]["world"] == world.world == "explore_v2"  # the default world
        assert config["explore_differences"] == world.differences()
        assert NeedsConfig.from_dict(config["needs"]) == NeedsConfig()
        assert config["explorer_policy"]["name"] == cell.policy
        assert config["explorer_policy"]["needs_config"] == SAME_NEEDS
        assert config["explorer_policy"]["rule"] == "map"
        assert config["alien_policy"]["name"] == "self"
        assert config["alien_policy"]["dependent_prob"] == 0.5
    times = run["trial_wall_time_s"]
    assert {(c, int(t)) for c, ts in times.items() for t in ts} == {
        (c.cell_id, t) for c in CELLS for t in range(3)
    }
    assert all(math.isfinite(s) and s >= 0 for ts in times.values() for s in ts.values())


def test_wall_times_are_measured_not_made_up(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("GUTREE_FAKE_DELAY", "0.02")  # the fake trial sleeps 20 ms
    _sweep(tmp_path, trials=1)
    times = json.loads((tmp_path / "run.json").read_text())["trial_wall_time_s"]
    assert all(s >= 0.02 for ts in times.values() for s in ts.values())


def test_twin_runs_have_byte_identical_records_and_differ_only_in_run_json(
    tmp_path: Path,
) -> None:
    """Wall times and timestamps live in run.json only, so the records need no exclusion."""
    _sweep(tmp_path / "a")
    _sweep(tmp_path / "b")
    for name in ("trials.jsonl", "trials.parquet", "trials.csv", "tables/cells.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    record = json.loads((tmp_path / "a" / "trials.jsonl").read_text().splitlines()[0])
    assert not any("wall" in k or k.startswith("_") for k in record)


def test_resume_keeps_the_first_start_and_adds_an_invocation(tmp_path: Path) -> None:
    _sweep(tmp_path, trials=2)
    first = json.loads((tmp_path / "run.json").read_text())
    _sweep(tmp_path, trials=2)
    second = json.loads((tmp_path / "run.json").read_text())
    assert second["started_at"] == first["started_at"]
    assert [i["ran"] for i in second["invocations"]] == [8, 0]
    assert [i["skipped"] for i in second["invocations"]] == [0, 8]
    assert second["trial_wall_time_s"] == first["trial_wall_time_s"]


def test_report_footer_prints_the_provenance(tmp_path: Path) -> None:
    _sweep(tmp_path)
    run = json.loads((tmp_path / "run.json").read_text())
    md = (tmp_path / "report.md").read_text()
    footer = md.split("## Provenance", 1)[1]
    commit = run["environment"]["gutree"]["commit"]
    assert f"gutree {gutree.__version__}, " in footer
    assert (f"commit {commit}" if commit else "not a git checkout") in footer
    assert f"numpy {np.__version__}" in footer and "pettingzoo" in footer
    assert f"Started {run['started_at']}, ended {run['ended_at']}" in footer
    assert "Trial wall times (12 trials" in footer
    html = (tmp_path / "report.html").read_text()
    assert "<h2>Provenance</h2>" in html and f"numpy {np.__version__}" in html


def test_version_flag(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--version"]) == 0
    assert capsys.readouterr().out == f"gutree {gutree.__version__}\n"

"""The record pipeline on the real simulator (default policies, a test fixture)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from gutree.domain.explore import TrialResult
from gutree.experiments.backends import LocalBackend
from gutree.experiments.grids import sweep_cells
from gutree.experiments.runner import run_specs
from gutree.experiments.spec import expand_specs
from gutree.experiments.summary import summarize
from helpers.sim_trial import sim_default_trial_record

pytestmark = pytest.mark.slow

SPECS = expand_specs(sweep_cells([10], [8, 12], ["gut-fc"]), 3, root_seed=4)


def test_records_carry_every_trial_result_metric() -> None:
    record = sim_default_trial_record(SPECS[0])
    for f in dataclasses.fields(TrialResult):
        if f.name not in ("policy", "alien_policy"):  # identity columns win
            assert f.name in record, f.name
    assert record["policy"] == "gut-fc" and record["seed"] == SPECS[0].seed
    assert sim_default_trial_record(SPECS[0]) == record


def test_real_trials_identical_with_one_and_two_workers(tmp_path: Path) -> None:
    manifest = {"root_seed": 4}
    one, _ = run_specs(SPECS, tmp_path / "1", LocalBackend(workers=1), manifest,
                       sim_default_trial_record, progress=False)  # fmt: skip
    two, _ = run_specs(SPECS, tmp_path / "2", LocalBackend(workers=2, chunk_size=1), manifest,
                       sim_default_trial_record, progress=False)  # fmt: skip
    assert one == two
    summaries = summarize(one, seed=4)
    assert all(s.n == 3 for s in summaries.values())


def test_run_trial_record_with_the_paper_policies_is_a_pure_function_of_the_spec() -> None:
    from gutree.experiments.trial import run_trial_record

    cells = sweep_cells([10], [8], ["gut-fc", "gut-nc"], ["self", "qmix-greedy"], ["poly"], [0])
    for spec in expand_specs(cells, 1, root_seed=6):
        first = run_trial_record(spec)
        assert run_trial_record(spec) == first
        assert (first["policy"], first["alien_policy"], first["info"]) == (
            spec.policy, spec.alien_policy, spec.info,
        )  # fmt: skip

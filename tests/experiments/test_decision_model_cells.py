"""The decision model as a dimension of the experiments: cells, specs, records, sweeps."""

from __future__ import annotations

import pytest

from gutree.errors import ConfigError
from gutree.experiments.grids import sweep_cells
from gutree.experiments.spec import Cell, make_spec
from gutree.experiments.trial import make_record, trial_parts


def test_the_cell_id_names_a_decision_model_other_than_the_papers() -> None:
    paper = Cell("sweep", 25, 25, "gut-fc", "self", "complete", 0)
    authors = Cell("sweep", 25, 25, "gut-fc", "self", "complete", 0, decision_model="authors-code")
    assert paper.cell_id == "sweep/25v25/gut-fc/self/complete/m0"  # ids of old runs unchanged
    assert authors.cell_id == "sweep/25v25/gut-fc/self/complete/m0/authors-code"


def test_a_bad_decision_model_is_refused_naming_the_field() -> None:
    with pytest.raises(ValueError, match=r"^decision_model: must be one of \('paper', "
                       r"'authors-code'\), got 'x'$"):  # fmt: skip
        Cell("sweep", 25, 25, "gut-fc", "self", "complete", 0, decision_model="x")


def test_sweeps_apply_it_to_the_policies_that_read_a_gut_only() -> None:
    cells = sweep_cells([25], [25], ["gut-fc", "qmix-greedy", "rush", "nearest"],
                        decision_model="authors-code")  # fmt: skip
    models = {c.policy: c.decision_model for c in cells}
    assert models == {"gut-fc": "authors-code", "qmix-greedy": "authors-code",
                      "rush": "paper", "nearest": "paper"}  # fmt: skip


def test_the_spec_builds_the_policy_with_it_and_the_record_names_it() -> None:
    cell = Cell("sweep", 6, 6, "gut-fc", "self", "complete", 0, decision_model="authors-code")
    spec = make_spec(cell, 0, 1)
    _, policy, _ = trial_parts(spec)
    assert policy.decision_model == "authors-code"  # type: ignore[attr-defined]
    record = make_record(spec, {"won": True, "steps": 3})
    assert record["decision_model"] == "authors-code" and list(record)[-1] == "decision_model"


def test_a_baseline_with_another_model_is_an_error_not_a_silent_paper_run() -> None:
    spec = make_spec(
        Cell("sweep", 6, 6, "rush", "self", "complete", 0, decision_model="authors-code"), 0, 1
    )
    with pytest.raises((ValueError, ConfigError), match="rush"):
        trial_parts(spec)

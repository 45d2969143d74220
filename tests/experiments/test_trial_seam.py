"""The trial seam: record layout, non-finite metrics, the test override."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.errors import ConfigError, GutreeError
from gutree.experiments.grids import sweep_cells
from gutree.experiments.spec import expand_specs
from gutree.experiments.trial import (
    TRIAL_FN_ENV,
    default_trial_fn,
    load_trial_fn,
    make_record,
    run_trial_record,
)

SPEC = expand_specs(sweep_cells([20], [30], ["gut-fc"]), 1, root_seed=1)[0]


def test_record_layout_and_identity_wins() -> None:
    rec = make_record(SPEC, {"steps": np.int64(9), "won": np.bool_(True), "x": np.float64(1.5),
                             "policy": "SomeClass"})  # fmt: skip
    assert list(rec) == ["cell", "trial", "seed", "explorers", "aliens", "policy",
                         "alien_policy", "info", "mountains", "won", "steps", "x",
                         "decision_model"]  # fmt: skip
    assert rec["policy"] == "gut-fc" and rec["won"] is True and type(rec["x"]) is float


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), [1, 2]])
def test_non_finite_or_non_scalar_metric_is_an_error(bad: object) -> None:
    with pytest.raises(GutreeError, match="metric x"):
        make_record(SPEC, {"won": False, "steps": 1, "x": bad})


def test_missing_won_is_an_error() -> None:
    with pytest.raises(GutreeError, match="won"):
        make_record(SPEC, {"steps": 1})


def test_trial_fn_override(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(TRIAL_FN_ENV, raising=False)
    assert default_trial_fn() is run_trial_record
    monkeypatch.setenv(TRIAL_FN_ENV, "helpers.fake_trial:fake_trial_record")
    assert default_trial_fn()(SPEC) == default_trial_fn()(SPEC)
    for bad in ("nocolon", "no_such_module_xyz:f", "experiments_fake_trial:FAKE_PATH"):
        with pytest.raises(ConfigError, match=TRIAL_FN_ENV):
            load_trial_fn(bad)

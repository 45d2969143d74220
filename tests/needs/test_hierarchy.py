"""The needs hierarchy: expectations and the gating rule."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.needs import (
    NeedsConfig,
    basic_expectation,
    gate_formation,
    needs_expectation,
    needs_levels,
    safety_expectation,
)
from gutree.needs.hierarchy import BASIC_UNMET, MET, SAFETY_UNMET

CFG = NeedsConfig()


def test_needs_expectation_is_the_weighted_sum() -> None:
    got = needs_expectation([[0.5, 2.0], [1.0, 1.0]], [[0.4, 0.25], [1.0, 0.0]])
    np.testing.assert_allclose(got, [0.7, 1.0])
    with pytest.raises(ValueError, match=r"probabilities must be in \[0, 1\]"):
        needs_expectation([1.0], [1.2])


def test_basic_need_counts_only_once_safety_is_met() -> None:
    np.testing.assert_allclose(safety_expectation([100, 50, 5], CFG), [1.0, 0.5, 0.05])
    np.testing.assert_allclose(basic_expectation([100, 50, 5], [80, 80, 80], CFG), [0.8, 0.8, 0.0])


def test_gating_levels_and_formations() -> None:
    levels = needs_levels([100, 5, 100, 9.99, 10], [100, 100, 5, 5, 10], CFG)
    assert levels.tolist() == [MET, SAFETY_UNMET, BASIC_UNMET, SAFETY_UNMET, MET]
    assert gate_formation("attack", MET) == "attack"
    assert gate_formation("attack", SAFETY_UNMET) == "retreat"
    assert gate_formation("attack", BASIC_UNMET) == "defend"


def test_thresholds_come_from_the_config() -> None:
    cfg = NeedsConfig(safety_threshold=0.5, basic_threshold=0.0)
    assert needs_levels([40, 60], [0, 0], cfg).tolist() == [SAFETY_UNMET, MET]

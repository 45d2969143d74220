"""Wilson and Newcombe intervals against published values; bootstrap determinism; n/a."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.experiments.stats import (
    bootstrap_ratio,
    bootstrap_ratio_difference,
    bootstrap_rng,
    newcombe_difference,
    ratio_of_totals,
    wilson,
)


@pytest.mark.parametrize(
    ("wins", "n", "low", "high"),
    [
        (5, 10, 0.2366, 0.7634),  # Wilson (1927); e.g. Newcombe (1998) table I
        (0, 10, 0.0, 0.2775),
        (10, 10, 0.7225, 1.0),
        (81, 263, 0.2553, 0.3662),  # Newcombe (1998), 81/263
    ],
)
def test_wilson_known_values(wins: int, n: int, low: float, high: float) -> None:
    iv = wilson(wins, n)
    assert iv.estimate == pytest.approx(wins / n)
    assert iv.low == pytest.approx(low, abs=1e-4)
    assert iv.high == pytest.approx(high, abs=1e-4)


def test_wilson_width_about_ten_points_at_100_trials() -> None:
    iv = wilson(50, 100)
    assert iv.low is not None and iv.high is not None
    assert 0.09 < (iv.high - iv.low) / 2 < 0.10


def test_newcombe_published_example() -> None:
    # Newcombe (1998), method 10, example 56/70 - 48/80: 0.0524 to 0.3339.
    iv = newcombe_difference(56, 70, 48, 80)
    assert iv.estimate == pytest.approx(0.2)
    assert iv.low == pytest.approx(0.0524, abs=1e-4)
    assert iv.high == pytest.approx(0.3339, abs=1e-4)


def test_bootstrap_is_seeded_and_contains_estimate() -> None:
    rng = np.random.default_rng(0)
    cost = rng.uniform(0, 100, 40)
    won = rng.random(40) < 0.5
    a = bootstrap_ratio(cost, won, bootstrap_rng(3, "cell|hp"))
    b = bootstrap_ratio(cost, won, bootstrap_rng(3, "cell|hp"))
    c = bootstrap_ratio(cost, won, bootstrap_rng(4, "cell|hp"))
    assert a == b and a != c
    assert a.estimate == pytest.approx(cost.sum() / won.sum())
    assert a.low is not None and a.high is not None
    assert a.low <= a.estimate <= a.high


def test_no_win_is_not_available_never_zero_or_inf() -> None:
    cost = [10.0, 20.0, 30.0]
    assert ratio_of_totals(cost, [0, 0, 0]) is None
    iv = bootstrap_ratio(cost, [0, 0, 0], bootstrap_rng(1, "x"))
    assert not iv.available and iv.format() == "n/a"
    diff = bootstrap_ratio_difference((cost, [1, 0, 1]), (cost, [0, 0, 0]), bootstrap_rng(1, "y"))
    assert not diff.available and diff.excludes_zero() == 0


def test_difference_interval_detects_a_real_gap() -> None:
    rng = np.random.default_rng(5)
    won = np.ones(50)
    high = bootstrap_ratio_difference(
        (rng.uniform(90, 110, 50), won), (rng.uniform(40, 60, 50), won), bootstrap_rng(0, "gap")
    )
    assert high.excludes_zero() == 1

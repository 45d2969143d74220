"""Published values: biased rock-paper-scissors, matching pennies, a saddle-point game."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.games import solve, solve_batch

# Biased RPS as in OpenSpiel's lp_solver_test.py (test_biased_rps): the row player's
# equilibrium is (1/16, 10/16, 5/16), value 0.
BIASED_RPS = [[0.0, -0.25, 0.5], [0.25, 0.0, -0.05], [-0.5, 0.05, 0.0]]
METHODS = ("auto", "support", "lp", "gambit")


@pytest.mark.parametrize("method", METHODS)
def test_biased_rps(method: str) -> None:
    eq = solve(BIASED_RPS, method=method)  # type: ignore[arg-type]
    np.testing.assert_allclose(eq.row_strategy, [1 / 16, 10 / 16, 5 / 16], atol=1e-12)
    np.testing.assert_allclose(eq.col_strategy, [1 / 16, 10 / 16, 5 / 16], atol=1e-12)
    assert abs(eq.value) <= 1e-12
    assert not eq.is_pure


@pytest.mark.parametrize("method", ("auto", "2x2", "support", "lp", "gambit"))
def test_matching_pennies(method: str) -> None:
    eq = solve([[1.0, -1.0], [-1.0, 1.0]], method=method)  # type: ignore[arg-type]
    np.testing.assert_allclose(eq.row_strategy, [0.5, 0.5], atol=1e-12)
    np.testing.assert_allclose(eq.col_strategy, [0.5, 0.5], atol=1e-12)
    assert abs(eq.value) <= 1e-12


def test_textbook_2x2() -> None:
    # [[3,-1],[-2,4]]: x = (3/5, 2/5), y = (1/2, 1/2), value 1.
    eq = solve([[3.0, -1.0], [-2.0, 4.0]])
    np.testing.assert_allclose(eq.row_strategy, [0.6, 0.4], atol=1e-12)
    np.testing.assert_allclose(eq.col_strategy, [0.5, 0.5], atol=1e-12)
    assert eq.value == pytest.approx(1.0, abs=1e-12)
    assert eq.method == "2x2"


@pytest.mark.parametrize("method", ("auto", "pure", "support", "lp"))
def test_saddle_point(method: str) -> None:
    # Row 1 / column 0 is the saddle point: 4 is the minimum of its row, maximum of its column.
    a = [[1.0, 5.0, 2.0], [4.0, 6.0, 5.0], [3.0, 0.0, 7.0]]
    eq = solve(a, method=method)  # type: ignore[arg-type]
    np.testing.assert_array_equal(eq.row_strategy, [0.0, 1.0, 0.0])
    np.testing.assert_array_equal(eq.col_strategy, [1.0, 0.0, 0.0])
    assert eq.value == 4.0
    assert eq.is_pure
    b = solve_batch(np.array([a]))
    assert b.is_pure[0] and b.values[0] == 4.0 and b.methods == ("pure",)

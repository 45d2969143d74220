"""The canonical selection rule on degenerate games, identical on every path."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.games import solve, solve_batch
from gutree.games.canonical import first_face

PATHS = ("auto", "support", "lp")


def _all_paths(a: list[list[float]]) -> list[tuple[np.ndarray, np.ndarray, float]]:
    arr = np.array(a, dtype=float)
    out = []
    for m in PATHS:
        eq = solve(arr, method=m)  # type: ignore[arg-type]
        out.append((eq.row_strategy, eq.col_strategy, eq.value))
    b = solve_batch(arr[None])
    out.append((b.row_strategies[0], b.col_strategies[0], float(b.values[0])))
    return out


@pytest.mark.parametrize(
    ("a", "x", "y", "v"),
    [
        # constant matrix: every profile is optimal -> first row, first column
        ([[2, 2, 2], [2, 2, 2]], [1, 0], [1, 0, 0], 2.0),
        # several saddle points (rows 0, 2 x columns 1, 2): smallest indices
        ([[2, 1, 1], [0, 0, -1], [3, 1, 1]], [1, 0, 0], [0, 1, 0], 1.0),
        # duplicate rows: supports {0,2} and {1,2} are optimal; {0,2} comes first
        ([[1, -1], [1, -1], [-1, 1]], [0.5, 0, 0.5], [0.5, 0.5], 0.0),
        # a continuum on one support: X* = {(t, 1-t), 1/3 <= t <= 2/3} -> barycentre
        ([[1, 3, 0], [1, 0, 3]], [0.5, 0.5], [1, 0, 0], 1.0),
        # row player has a pure optimal strategy although there is no saddle point
        ([[0, 0], [1, -1], [-1, 1]], [1, 0, 0], [0.5, 0.5], 0.0),
    ],
)
def test_rule(a: list[list[float]], x: list[float], y: list[float], v: float) -> None:
    for xs, ys, val in _all_paths(a):
        np.testing.assert_allclose(xs, x, atol=1e-12)
        np.testing.assert_allclose(ys, y, atol=1e-12)
        assert val == pytest.approx(v, abs=1e-12)


def test_large_game_search_matches_enumeration() -> None:
    """The LP search used beyond the enumeration size agrees with the enumeration."""
    rng = np.random.default_rng(7)
    for _ in range(30):
        a = rng.integers(-1, 2, (4, 4)).astype(float)
        a = np.vstack([a, a[0]])
        eq = solve(a, method="support")
        np.testing.assert_allclose(first_face(a, eq.value), eq.row_strategy, atol=1e-9)
        np.testing.assert_allclose(first_face(-a.T, -eq.value), eq.col_strategy, atol=1e-9)


def test_large_degenerate_game_by_lp() -> None:
    # Six matching-pennies blocks on the diagonal, zeros elsewhere: value 0, no saddle point,
    # optimal strategies mix within any blocks; the first support is {0, 1} for both.
    a = np.kron(np.eye(6), np.array([[1.0, -1.0], [-1.0, 1.0]]))
    expected = np.zeros(12)
    expected[:2] = 0.5
    eq = solve(a)
    assert eq.method == "lp"
    np.testing.assert_allclose(eq.row_strategy, expected, atol=1e-12)
    np.testing.assert_allclose(eq.col_strategy, expected, atol=1e-12)
    assert abs(eq.value) <= 1e-12
    b = solve_batch(np.stack([a, a]))
    np.testing.assert_array_equal(b.row_strategies[1], eq.row_strategy)

"""Property tests: what makes an equilibrium one, on random, integer and degenerate games."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from gutree.games import maxmin, minmax, regret, solve, solve_batch, tolerance

shapes = st.tuples(st.integers(1, 5), st.integers(1, 5))
floats = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
small_ints = st.integers(-3, 3).map(float)


def float_games() -> st.SearchStrategy[np.ndarray]:
    return shapes.flatmap(lambda s: arrays(np.float64, s, elements=floats))


def int_games() -> st.SearchStrategy[np.ndarray]:
    return shapes.flatmap(lambda s: arrays(np.float64, s, elements=small_ints))


@st.composite
def degenerate_games(draw: st.DrawFn) -> np.ndarray:
    """Duplicate rows/columns, constant blocks, scaled copies: many equilibria."""
    r, c = draw(shapes)
    base = draw(arrays(np.float64, (r, c), elements=small_ints))
    kind = draw(st.sampled_from(["dup_row", "dup_col", "const", "both", "rank1"]))
    if kind == "dup_row":
        base = np.vstack([base, base[draw(st.integers(0, r - 1))]])
    elif kind == "dup_col":
        base = np.hstack([base, base[:, [draw(st.integers(0, c - 1))]]])
    elif kind == "const":
        base = np.full((r, c), draw(small_ints))
    elif kind == "both":
        base = np.vstack([base, base])
        base = np.hstack([base, base])[:5, :5]
    else:
        u = draw(arrays(np.float64, r, elements=small_ints))
        w = draw(arrays(np.float64, c, elements=small_ints))
        base = np.outer(u, w)
    return base


def check_equilibrium(a: np.ndarray) -> None:
    tol = tolerance(a)
    eq = solve(a)
    x, y = eq.row_strategy, eq.col_strategy
    for z in (x, y):
        assert np.isfinite(z).all()
        assert z.min() >= 0.0
        assert abs(z.sum() - 1.0) <= 1e-12
    rr, cr = regret(a, x, y)
    assert rr <= tol and cr <= tol
    assert maxmin(a) - tol <= eq.value <= minmax(a) + tol
    assert abs(eq.value - float(x @ a @ y)) <= tol
    assert eq.is_pure == (x.max() == 1.0 and y.max() == 1.0)
    b = solve_batch(a[None])
    np.testing.assert_array_equal(b.row_strategies[0], x)
    np.testing.assert_array_equal(b.col_strategies[0], y)
    assert b.values[0] == eq.value
    assert bool(b.is_pure[0]) == eq.is_pure
    assert b.methods[0] == eq.method
    twin = solve(a.copy())
    np.testing.assert_array_equal(twin.row_strategy, x)


@settings(max_examples=300, deadline=None)
@given(float_games())
def test_float_games(a: np.ndarray) -> None:
    check_equilibrium(a)


@settings(max_examples=300, deadline=None)
@given(int_games())
def test_integer_games(a: np.ndarray) -> None:
    check_equilibrium(a)


@settings(max_examples=300, deadline=None)
@given(degenerate_games())
def test_degenerate_games(a: np.ndarray) -> None:
    check_equilibrium(a)


@settings(max_examples=60, deadline=None)
@given(st.one_of(int_games(), degenerate_games()))
def test_lp_path_agrees_with_auto(a: np.ndarray) -> None:
    """The canonical rule holds on every path: the LP answer equals the enumeration's."""
    tol = tolerance(a)
    auto = solve(a)
    lp = solve(a, method="lp")
    np.testing.assert_allclose(lp.row_strategy, auto.row_strategy, atol=1e-9)
    np.testing.assert_allclose(lp.col_strategy, auto.col_strategy, atol=1e-9)
    assert abs(lp.value - auto.value) <= tol


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 40), shapes, st.integers(0, 2**32 - 1))
def test_batch_equals_solve(n: int, shape: tuple[int, int], seed: int) -> None:
    rng = np.random.default_rng(seed)
    p = rng.integers(-2, 3, (n, *shape)).astype(float)
    p[: n // 2] = rng.uniform(-1e3, 1e3, (n // 2, *shape))
    b = solve_batch(p)
    assert b.row_strategies.shape == (n, shape[0]) and b.col_strategies.shape == (n, shape[1])
    for k in range(n):
        eq = solve(p[k])
        np.testing.assert_array_equal(b.row_strategies[k], eq.row_strategy)
        np.testing.assert_array_equal(b.col_strategies[k], eq.col_strategy)
        assert b.values[k] == eq.value
        assert b[k].method == eq.method

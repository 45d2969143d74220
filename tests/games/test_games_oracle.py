"""Oracle: pygambit's exact rational LP on >= 2,000 games; solve and solve_batch each checked."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pygambit
import pytest

from gutree.games import solve, solve_batch, tolerance

SIZES = [(1, 4), (2, 2), (2, 3), (3, 2), (3, 3), (5, 5), (10, 10)]
PER_FAMILY = {(10, 10): 34}
FAMILIES = ("float", "int", "dup", "const", "rank1", "scaled")


def _games(shape: tuple[int, int], family: str, n: int, rng: np.random.Generator) -> np.ndarray:
    r, c = shape
    if family == "float":
        return rng.uniform(-1e3, 1e3, (n, r, c))
    ints = rng.integers(-3, 4, (n, r, c)).astype(float)
    if family == "int":
        return ints
    if family == "dup":
        ints[:, -1, :] = ints[:, 0, :]
        ints[:, :, -1] = ints[:, :, 0]
        return ints
    if family == "const":
        return np.repeat(rng.integers(-3, 4, (n, 1, 1)).astype(float), r, 1).repeat(c, 2)
    if family == "rank1":
        return np.einsum("ni,nj->nij", rng.integers(-2, 3, (n, r)), rng.integers(-2, 3, (n, c)))
    return rng.uniform(-1, 1, (n, r, c)) * 1e-3  # tiny scale: absolute tolerance 1e-9


def _exact_value(a: np.ndarray) -> Fraction:
    m = np.array([[Fraction(float(v)) for v in row] for row in a], dtype=object)
    game = pygambit.StrategicGame.from_arrays(m, -m)
    res = pygambit.nash.lp_solve(game, rational=True)
    assert res.success
    player = next(iter(game.players))
    return Fraction(res.equilibrium.payoffs[player])


def _check(a: np.ndarray, x: np.ndarray, y: np.ndarray, value: float, exact: Fraction) -> None:
    tol = tolerance(a)
    assert abs(Fraction(value) - exact) <= Fraction(tol)
    # the strategies secure the exact value within the tolerance (no profitable deviation)
    assert float((x @ a).min()) >= float(exact) - tol
    assert float((a @ y).max()) <= float(exact) + tol


@pytest.mark.slow
@pytest.mark.parametrize("shape", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_against_pygambit(shape: tuple[int, int]) -> None:
    rng = np.random.default_rng(np.random.SeedSequence([2, *shape]))
    n = PER_FAMILY.get(shape, 50)
    total = 0
    for family in FAMILIES:
        p = _games(shape, family, n, rng).astype(float)
        batch = solve_batch(p)
        for k in range(n):
            exact = _exact_value(p[k])
            eq = solve(p[k])
            _check(p[k], eq.row_strategy, eq.col_strategy, eq.value, exact)
            _check(p[k], batch.row_strategies[k], batch.col_strategies[k], batch.values[k], exact)
            total += 1
    assert total == n * len(FAMILIES)


def test_oracle_covers_2000_games() -> None:
    counts = [PER_FAMILY.get(s, 50) * len(FAMILIES) for s in SIZES]
    assert sum(counts) >= 2000

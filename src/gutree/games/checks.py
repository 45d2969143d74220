"""Checks of strategies and equilibria: security values and regrets."""

from __future__ import annotations

import numpy as np

from gutree.games.game import FloatArray, ZeroSumGame, check_game


def maxmin(game: object) -> float:
    """Row player's pure security value ``max_i min_j A[i, j]``."""
    a = check_game(game)
    return float(a.min(axis=1).max())


def minmax(game: object) -> float:
    """Column player's pure security value ``min_j max_i A[i, j]``."""
    a = check_game(game)
    return float(a.max(axis=0).min())


def check_strategy(z: object, n: int, name: str) -> FloatArray:
    """Validate a probability vector of length ``n``; raise ValueError naming ``name``."""
    arr = np.asarray(z, dtype=np.float64)
    if arr.shape != (n,):
        raise ValueError(f"{name}: expected shape ({n},), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name}: must be finite, got NaN or inf")
    if arr.min() < -1e-12 or abs(arr.sum() - 1.0) > 1e-9:
        raise ValueError(f"{name}: must be a probability vector (>= 0, sum 1)")
    return arr


def regret_values(a: FloatArray, x: FloatArray, y: FloatArray) -> tuple[float, float]:
    """Unchecked :func:`regret` on arrays."""
    ay = a @ y
    v = float(x @ ay)
    return float(ay.max()) - v, v - float((x @ a).min())


def regret(game: ZeroSumGame | object, x: object, y: object) -> tuple[float, float]:
    """Regrets of the profile ``(x, y)``.

    Returns
    -------
    (row_regret, col_regret)
        ``row_regret = max_i (A y)_i - x^T A y``: what the row player gains by the best
        deviation; ``col_regret = x^T A y - min_j (x^T A)_j``: likewise for the column
        player. Both are >= 0 up to rounding; ``(x, y)`` is an equilibrium iff both are 0.
    """
    a = check_game(game)
    xs = check_strategy(x, a.shape[0], "row strategy")
    ys = check_strategy(y, a.shape[1], "col strategy")
    return regret_values(a, xs, ys)

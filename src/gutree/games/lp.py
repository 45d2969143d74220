"""Linear-programming solver (HiGHS through scipy), with the status always checked and the
answer polished on its support."""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.optimize import linprog

from gutree.errors import SolverError
from gutree.games.checks import regret_values
from gutree.games.game import PTOL, FloatArray, tolerance


def maxmin_lp(a: FloatArray) -> dict[str, Any]:
    """The row player's LP as ``scipy.optimize.linprog`` keyword arguments: variables
    ``(x, v)``, minimise ``-v`` subject to ``x^T A >= v`` and ``x`` in the simplex."""
    r, c = a.shape
    cost = np.zeros(r + 1)
    cost[-1] = -1.0
    a_eq = np.ones((1, r + 1))
    a_eq[0, -1] = 0.0
    return {
        "c": cost,
        "A_ub": np.hstack([-a.T, np.ones((c, 1))]),
        "b_ub": np.zeros(c),
        "A_eq": a_eq,
        "b_eq": [1.0],
        "bounds": [(0.0, None)] * r + [(None, None)],
    }


def _lp_row(a: FloatArray) -> tuple[FloatArray, FloatArray, float]:
    """Maximise v subject to ``x^T A >= v``, ``x`` in the simplex; return (x, y, v).

    ``y`` is read from the duals of the column constraints.
    """
    r = a.shape[0]
    res = linprog(**maxmin_lp(a), method="highs")
    if res.status != 0:
        raise SolverError(
            f"LP: HiGHS did not reach an optimum (status {res.status}: {res.message})"
        )
    z = np.asarray(res.x, dtype=np.float64)
    duals = -np.asarray(res.ineqlin.marginals, dtype=np.float64)
    x = np.clip(z[:r], 0.0, None)
    y = np.clip(duals, 0.0, None)
    if x.sum() <= 0 or y.sum() <= 0:
        raise SolverError("LP: HiGHS returned a zero strategy")
    return x / x.sum(), y / y.sum(), float(z[-1])


def _polish_side(m: FloatArray) -> FloatArray | None:
    """Least-squares solve of ``z^T m = v 1``, ``1^T z = 1``; return ``z`` or None."""
    k, q = m.shape
    lhs = np.zeros((q + 1, k + 1))
    lhs[:q, :k] = m.T
    lhs[:q, k] = -1.0
    lhs[q, :k] = 1.0
    rhs = np.zeros(q + 1)
    rhs[q] = 1.0
    sol = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
    z = sol[:k]
    if not np.isfinite(z).all() or z.min() < -PTOL:
        return None
    z = np.clip(z, 0.0, None)
    out: FloatArray = z / z.sum()
    return out


def polish(a: FloatArray, x: FloatArray, y: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Re-solve the indifference system on the supports of ``x`` and ``y``.

    The polished pair is kept when its regret is no larger than the input's.
    """
    rows = np.flatnonzero(x > PTOL)
    cols = np.flatnonzero(y > PTOL)
    xs = _polish_side(a[np.ix_(rows, cols)])
    ys = _polish_side(a[np.ix_(rows, cols)].T)
    if xs is None or ys is None:
        return x, y
    px = np.zeros_like(x)
    py = np.zeros_like(y)
    px[rows] = xs
    py[cols] = ys
    if max(regret_values(a, px, py)) <= max(regret_values(a, x, y)):
        return px, py
    return x, y


def solve_lp(a: FloatArray) -> tuple[FloatArray, FloatArray, float]:
    """Solve a validated game by LP; return polished ``(x, y, value)``.

    Raises
    ------
    SolverError
        If HiGHS fails or the polished answer still violates the tolerance.
    """
    x, y, _ = _lp_row(a)
    x, y = polish(a, x, y)
    tol = tolerance(a)
    rr, cr = regret_values(a, x, y)
    if max(rr, cr) > tol:
        raise SolverError(f"LP: regret {max(rr, cr):.3g} exceeds the tolerance {tol:.3g}")
    return x, y, float(x @ a @ y)

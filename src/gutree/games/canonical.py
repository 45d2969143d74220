"""The canonical selection rule for games with several equilibria.

In a zero-sum game the equilibria form a product ``X* x Y*`` of two polytopes, so each
player's strategy is chosen separately:

1. among the player's optimal strategies take the *first support* ``S*``: the smallest
   support size, ties broken lexicographically by the sorted strategy indices
   (``{0, 2} < {1, 2}``). A pure optimal strategy is a support of size 1, so a game with
   saddle points gets its first maximin row and first minimax column;
2. the optimal strategies with support inside ``S*`` form a face of the polytope; return
   the barycentre of its vertices (the mean of the distinct extreme optimal strategies
   whose support is ``S*``). When that face is one point this is that point.

Small games apply the rule by enumerating every extreme optimal strategy
(:mod:`gutree.games.small`). An LP answer is canonical as it stands when it is certified
unique (square nonsingular support, strictly complementary); otherwise the rule is applied
by enumeration when the game is small enough, else by the LP search :func:`first_face`.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np
from scipy.optimize import linprog

from gutree.errors import SolverError
from gutree.games.game import PTOL, FloatArray, tolerance

#: Work limits of the search for large degenerate games (numbers of LPs / linear solves).
MAX_SUPPORT_LPS = 5000
MAX_FACE_SOLVES = 50000


def certified_unique(a: FloatArray, x: FloatArray, y: FloatArray, tol: float) -> bool:
    """True if ``(x, y)`` is provably the only equilibrium (within ``tol``)."""
    rows = np.flatnonzero(x > PTOL)
    cols = np.flatnonzero(y > PTOL)
    if rows.size != cols.size:
        return False
    v = float(x @ a @ y)
    if rows.size > 1:
        sub = a[np.ix_(rows, cols)]
        border = np.zeros((rows.size + 1, rows.size + 1))
        border[:-1, :-1] = sub
        border[:-1, -1] = -1.0
        border[-1, :-1] = 1.0
        if np.linalg.cond(border) > 1e10:
            return False
    xa = x @ a
    ay = a @ y
    out_c = np.ones(a.shape[1], dtype=bool)
    out_c[cols] = False
    out_r = np.ones(a.shape[0], dtype=bool)
    out_r[rows] = False
    return bool(np.all(xa[out_c] > v + tol) and np.all(ay[out_r] < v - tol))


def _feasible(a_s: FloatArray, v: float, tol: float) -> bool:
    """Is there ``z >= 0``, ``sum z = 1`` with ``z^T a_s >= v - tol``?"""
    k, c = a_s.shape
    res = linprog(
        np.zeros(k),
        A_ub=-a_s.T,
        b_ub=np.full(c, -(v - tol)),
        A_eq=np.ones((1, k)),
        b_eq=[1.0],
        bounds=[(0.0, None)] * k,
        method="highs",
    )
    if res.status not in (0, 2):
        raise SolverError(f"canonical: HiGHS failed (status {res.status}: {res.message})")
    return bool(res.status == 0)


def first_face(a: FloatArray, v: float) -> FloatArray:
    """Canonical optimal strategy of the row player (maximiser of ``a``) of value ``v``.

    Raises
    ------
    SolverError
        If the search would exceed :data:`MAX_SUPPORT_LPS` or :data:`MAX_FACE_SOLVES`.
    """
    r, c = a.shape
    tol = tolerance(a)
    budget = MAX_SUPPORT_LPS
    for k in range(1, r + 1):
        for s in combinations(range(r), k):
            budget -= 1
            if budget < 0:
                raise SolverError(
                    f"canonical: degenerate {r}x{c} game needs more than {MAX_SUPPORT_LPS} "
                    "support LPs"
                )
            rows = list(s)
            if _feasible(a[rows], v, tol):
                return _face_barycentre(a, rows, v, tol)
    raise SolverError("canonical: no optimal support found")


def _face_barycentre(a: FloatArray, rows: list[int], v: float, tol: float) -> FloatArray:
    r, c = a.shape
    k = len(rows)
    sub = a[rows]
    verts: list[FloatArray] = []
    solves = 0
    for tight in combinations(range(c), k - 1):
        solves += 1
        if solves > MAX_FACE_SOLVES:
            raise SolverError(
                f"canonical: degenerate {r}x{c} game needs more than {MAX_FACE_SOLVES} "
                "vertex solves"
            )
        lhs = np.vstack([sub[:, list(tight)].T, np.ones((1, k))])
        rhs = np.concatenate([np.full(k - 1, v), [1.0]])
        if abs(np.linalg.det(lhs)) <= 1e-12 * max(1.0, float(np.abs(lhs).max())) ** k:
            continue
        z = np.linalg.solve(lhs, rhs)
        if z.min() <= PTOL or (z @ sub).min() < v - tol:
            continue
        if all(np.abs(z - w).max() > 1e-9 for w in verts):
            verts.append(z)
    if not verts:
        raise SolverError(f"canonical: no vertex found on the optimal face {rows}")
    out = np.zeros(r)
    out[rows] = np.mean(verts, axis=0)
    return out

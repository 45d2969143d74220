"""Exact solver for small zero-sum games, compiled with numba.

One scalar routine, :func:`solve_small`, is used by both ``solve`` and ``solve_batch``, so
the two give bit-identical answers. It runs, in order:

1. the pure saddle-point test (``minmax - maxmin <= tol``): the first maximin row and the
   first minimax column (size-1 supports, lexicographically smallest);
2. the closed form of a 2x2 game without a saddle point (its equilibrium is unique and
   completely mixed);
3. Shapley-Snow kernel (square support) enumeration: for every pair of supports ``I, J``
   with ``|I| = |J| = k >= 2`` (in order of ``k``, then lexicographically) the
   indifference systems ``x_I^T A[I, J] = v 1``, ``1^T x_I = 1`` and
   ``A[I, J] y_J = v 1``, ``1^T y_J = 1`` are solved; a solution that is a probability
   vector and optimal against every pure strategy (within ``tol``) is an extreme optimal
   pair. A pair that is strictly complementary (every unused strategy loses by more than
   ``tol``) and has full support ``I, J`` is the unique equilibrium and is returned at once;
   otherwise all extreme optimal strategies are collected and the canonical rule of
   :mod:`gutree.games.canonical` is applied per player.

Return codes: method 0 ``pure``, 1 ``2x2``, 2 ``support``; status 0 ok, 1 failed (the
caller falls back to the LP).
"""

from __future__ import annotations

from functools import lru_cache
from math import comb

import numpy as np

from gutree._jit import compiled
from gutree.games.kernels import (
    _certified,
    _certified_k,
    _finish,
    _general,
    _mask,
    _ncomb,
    _next_comb,
    _normalise,
    _pass2,
    _pass3,
    _regret_ok,
    support_less,
)
from gutree.games.pure import quick

#: Largest number of square support pairs enumerated by the "support" method in ``auto``.
MAX_KERNELS = 300


@lru_cache(maxsize=256)
def n_kernels(r: int, c: int) -> int:
    """Number of square support pairs of size >= 2 of an ``r x c`` game."""
    return sum(comb(r, k) * comb(c, k) for k in range(2, min(r, c) + 1))


@compiled
def _mean_distinct(cand: np.ndarray, masks: np.ndarray, ncand: int, out: np.ndarray) -> None:
    """Write into ``out`` the mean of the distinct candidates with the first support."""
    best = 0
    for t in range(1, ncand):
        if support_less(masks[t], masks[best]):
            best = t
    n = cand.shape[1]
    cnt = 0
    for t in range(ncand):
        if masks[t] != masks[best]:
            continue
        dup = False
        for u in range(t):
            if masks[u] != masks[best]:
                continue
            d = 0.0
            for i in range(n):
                d = max(d, abs(cand[t, i] - cand[u, i]))
            if d <= 1e-9:
                dup = True
                break
        if not dup:
            cnt += 1
            for i in range(n):
                out[i] += cand[t, i]
    for i in range(n):
        out[i] /= cnt


@compiled
def _workspace(r: int, c: int):  # type: ignore[no-untyped-def]
    kmax = min(r, c)
    ktot = 0
    for k in range(2, kmax + 1):
        ktot += _ncomb(r, k) * _ncomb(c, k)
    ktot = max(ktot, 1)
    return (
        np.zeros((ktot, r)),
        np.zeros((ktot, c)),
        np.zeros(ktot, dtype=np.int64),
        np.zeros(ktot, dtype=np.int64),
        np.empty((kmax + 1, kmax + 1)),
        np.empty(kmax + 1),
        np.empty(r),
        np.empty(c),
        np.empty(kmax, dtype=np.int64),
        np.empty(kmax, dtype=np.int64),
    )


@compiled
def _finite(v, x, y):  # type: ignore[no-untyped-def]
    """True when the value and both strategies are finite."""
    ok = np.isfinite(v)
    for i in range(x.shape[0]):
        ok = ok and np.isfinite(x[i])
    for j in range(y.shape[0]):
        ok = ok and np.isfinite(y[j])
    return ok


@compiled
def solve_small(a: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[float, int, int]:
    """Solve one game; write the strategies into zeroed ``x``, ``y``; return (v, method, status).

    A non-finite answer is reported as status 1, so the caller takes the checked LP path.
    """
    r, c = a.shape
    done, v, code, tol, amax = quick(a, x, y)
    if done:
        return float(v), int(code), 0 if _finite(v, x, y) else 1
    ok, v = fast(a, x, y, tol, amax)
    if ok:
        return float(v), 2, 0 if _finite(v, x, y) else 1
    x[:] = 0.0
    y[:] = 0.0
    cx, cy, mx, my, m, b, xs, ys, ii, jj = _workspace(r, c)
    v, code, status = _enumerate(a, x, y, tol, amax, cx, cy, mx, my, m, b, xs, ys, ii, jj)
    return float(v), int(code), int(status) if _finite(v, x, y) else 1


@compiled
def fast(a, x, y, tol, amax):  # type: ignore[no-untyped-def]
    """Kernel enumeration without workspace for games with ``min(r, c) <= 3``.

    Visits the kernels in the same order as :func:`_enumerate` and returns
    ``(True, v)`` with the strategies in ``x, y`` when the first optimal kernel met is
    certified unique -- exactly what ``_enumerate`` returns then. Otherwise ``(False, 0)``
    (x, y are scratch) and the caller runs ``_enumerate``.
    """
    r, c = a.shape
    if min(r, c) > 3:
        return False, 0.0
    thresh = 1e-12 * max(1.0, amax)
    for i0 in range(r):
        for i1 in range(i0 + 1, r):
            for j0 in range(c):
                for j1 in range(j0 + 1, c):
                    ok, v = _pass2(a, i0, i1, j0, j1, tol, thresh, x, y)
                    if ok:
                        if _certified_k(a, x, y, v, tol, 2):
                            return _finish(a, x, y, tol)
                        return False, 0.0
    if min(r, c) < 3:
        return False, 0.0
    for i0 in range(r):
        for i1 in range(i0 + 1, r):
            for i2 in range(i1 + 1, r):
                for j0 in range(c):
                    for j1 in range(j0 + 1, c):
                        for j2 in range(j1 + 1, c):
                            ok, v = _pass3(a, i0, i1, i2, j0, j1, j2, tol, thresh, x, y)
                            if ok:
                                if _certified_k(a, x, y, v, tol, 3):
                                    return _finish(a, x, y, tol)
                                return False, 0.0
    return False, 0.0


@compiled
def _enumerate(a, x, y, tol, amax, cx, cy, mx, my, m, b, xs, ys, ii, jj):  # type: ignore[no-untyped-def]
    """Kernel enumeration (step 3 of the module docstring)."""
    r, c = a.shape
    kmax = min(r, c)
    ncand = 0
    thresh = 1e-12 * max(1.0, amax)
    for k in range(2, kmax + 1):
        for t in range(k):
            ii[t] = t
        more_i = True
        while more_i:
            for t in range(k):
                jj[t] = t
            more_j = True
            while more_j:
                if k == 2:
                    feasible, vx = _pass2(a, ii[0], ii[1], jj[0], jj[1], tol, thresh, xs, ys)
                elif k == 3:
                    feasible, vx = _pass3(
                        a, ii[0], ii[1], ii[2], jj[0], jj[1], jj[2], tol, thresh, xs, ys
                    )
                else:
                    feasible, vx = _general(a, ii, jj, k, m, b, xs, ys, tol, thresh)
                if feasible:
                    if _certified(a, xs, ys, vx, tol, ii, jj, k):
                        _normalise(xs)
                        _normalise(ys)
                        x[:] = xs
                        y[:] = ys
                        ok, v = _regret_ok(a, x, y, tol)
                        return v, 2, 0 if ok else 1
                    _normalise(xs)
                    _normalise(ys)
                    cx[ncand] = xs
                    cy[ncand] = ys
                    mx[ncand] = _mask(xs)
                    my[ncand] = _mask(ys)
                    ncand += 1
                more_j = _next_comb(jj, k, c)
            more_i = _next_comb(ii, k, r)
    if ncand == 0:
        return 0.0, 2, 1
    x[:] = 0.0
    y[:] = 0.0
    _mean_distinct(cx, mx, ncand, x)
    _mean_distinct(cy, my, ncand, y)
    ok, v = _regret_ok(a, x, y, tol)
    return v, 2, 0 if ok else 1


@compiled
def solve_small_batch(
    p: np.ndarray, xs: np.ndarray, ys: np.ndarray, vs: np.ndarray, codes: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Solve ``p[k]`` for every ``k`` into the outputs; return (status, is_pure) arrays."""
    n, r, c = p.shape
    status = np.zeros(n, dtype=np.int8)
    pure = np.zeros(n, dtype=np.bool_)
    cx, cy, mx, my, m, b, xw, yw, ii, jj = _workspace(r, c)
    aw = np.empty((r, c))
    x = np.empty(r)
    y = np.empty(c)
    for k in range(n):
        for i in range(r):
            for j in range(c):
                aw[i, j] = p[k, i, j]
        x[:] = 0.0
        y[:] = 0.0
        done, v, meth, tol, amax = quick(aw, x, y)
        st = 0
        if not done:
            ok, v = fast(aw, x, y, tol, amax)
            if not ok:
                x[:] = 0.0
                y[:] = 0.0
                v, meth, st = _enumerate(aw, x, y, tol, amax, cx, cy, mx, my, m, b, xw, yw, ii, jj)
        xmax = 0.0
        for i in range(r):
            xs[k, i] = x[i]
            xmax = max(xmax, x[i])
        ymax = 0.0
        for j in range(c):
            ys[k, j] = y[j]
            ymax = max(ymax, y[j])
        vs[k] = v
        codes[k] = meth
        # a non-finite answer never leaves: the game goes to the checked LP path instead
        status[k] = st if _finite(v, x, y) else 1
        pure[k] = meth == 0 or (meth != 1 and xmax == 1.0 and ymax == 1.0)
    return status, pure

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

from math import comb

import numba as nb
import numpy as np

from gutree.games.game import RTOL

#: A probability below this is treated as zero when reading a support.
PTOL = 1e-10
#: Largest number of square support pairs enumerated by the "support" method in ``auto``.
MAX_KERNELS = 300


def n_kernels(r: int, c: int) -> int:
    """Number of square support pairs of size >= 2 of an ``r x c`` game."""
    return sum(comb(r, k) * comb(c, k) for k in range(2, min(r, c) + 1))


@nb.njit(cache=True)
def _popcount(m: int) -> int:
    n = 0
    while m:
        m &= m - 1
        n += 1
    return n


@nb.njit(cache=True)
def support_less(a: int, b: int) -> bool:
    """True if support bitmask ``a`` precedes ``b``: smaller size, then lexicographic."""
    pa = _popcount(a)
    pb = _popcount(b)
    if pa != pb:
        return pa < pb
    d = a ^ b
    if d == 0:
        return False
    low = d & -d
    return (a & low) != 0


@nb.njit(cache=True, inline="always")
def _next_comb(idx: np.ndarray, k: int, n: int) -> bool:
    i = k - 1
    while i >= 0 and idx[i] == n - k + i:
        i -= 1
    if i < 0:
        return False
    idx[i] += 1
    for j in range(i + 1, k):
        idx[j] = idx[j - 1] + 1
    return True


@nb.njit(cache=True)
def _gauss(m: np.ndarray, b: np.ndarray, n: int, thresh: float) -> bool:
    """Solve ``m[:n,:n] z = b[:n]`` in place (partial pivoting); False if singular."""
    for col in range(n):
        piv = col
        best = abs(m[col, col])
        for row in range(col + 1, n):
            if abs(m[row, col]) > best:
                best = abs(m[row, col])
                piv = row
        if best <= thresh:
            return False
        if piv != col:
            for t in range(n):
                tmp = m[col, t]
                m[col, t] = m[piv, t]
                m[piv, t] = tmp
            tmp = b[col]
            b[col] = b[piv]
            b[piv] = tmp
        for row in range(col + 1, n):
            f = m[row, col] / m[col, col]
            if f != 0.0:
                for t in range(col, n):
                    m[row, t] -= f * m[col, t]
                b[row] -= f * b[col]
    for col in range(n - 1, -1, -1):
        s = b[col]
        for t in range(col + 1, n):
            s -= m[col, t] * b[t]
        b[col] = s / m[col, col]
    return True


@nb.njit(cache=True)
def _pure(a: np.ndarray, x: np.ndarray, y: np.ndarray, tol: float) -> tuple[bool, float]:
    r, c = a.shape
    lo = -np.inf
    ib = 0
    for i in range(r):
        m = a[i, 0]
        for j in range(1, c):
            m = min(m, a[i, j])
        if m > lo:
            lo = m
            ib = i
    hi = np.inf
    jb = 0
    for j in range(c):
        m = a[0, j]
        for i in range(1, r):
            m = max(m, a[i, j])
        if m < hi:
            hi = m
            jb = j
    if hi - lo <= tol:
        x[ib] = 1.0
        y[jb] = 1.0
        return True, a[ib, jb]
    return False, 0.0


@nb.njit(cache=True)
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


@nb.njit(cache=True)
def _regret_ok(a: np.ndarray, x: np.ndarray, y: np.ndarray, tol: float) -> tuple[bool, float]:
    r, c = a.shape
    v = 0.0
    ay_max = -np.inf
    for i in range(r):
        s = 0.0
        for j in range(c):
            s += a[i, j] * y[j]
        v += x[i] * s
        ay_max = max(ay_max, s)
    xa_min = np.inf
    for j in range(c):
        s = 0.0
        for i in range(r):
            s += x[i] * a[i, j]
        xa_min = min(xa_min, s)
    return (ay_max - v <= tol) and (v - xa_min <= tol), v


@nb.njit(cache=True, inline="always")
def _normalise(z: np.ndarray) -> None:
    s = 0.0
    for i in range(z.shape[0]):
        if z[i] < PTOL:
            z[i] = 0.0
        s += z[i]
    for i in range(z.shape[0]):
        z[i] /= s


@nb.njit(cache=True)
def _absmax(a: np.ndarray) -> float:
    r, c = a.shape
    m = 0.0
    for i in range(r):
        for j in range(c):
            m = max(m, abs(a[i, j]))
    return m


@nb.njit(cache=True)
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


@nb.njit(cache=True)
def solve_small(a: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[float, int, int]:
    """Solve one game; write the strategies into zeroed ``x``, ``y``; return (v, method, status)."""
    r, c = a.shape
    cx, cy, mx, my, m, b, xs, ys, ii, jj = _workspace(r, c)
    v, code, status = _solve_ws(a, x, y, cx, cy, mx, my, m, b, xs, ys, ii, jj)
    return float(v), int(code), int(status)


@nb.njit(cache=True)
def quick(a: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[bool, float, int, float, float]:
    """Steps 1-2: saddle point, then the 2x2 closed form; (done, v, method, tol, max|A|)."""
    r, c = a.shape
    amax = _absmax(a)
    tol = RTOL * max(1.0, amax)
    ok, v = _pure(a, x, y, tol)
    if ok:
        return True, v, 0, tol, amax
    if r == 2 and c == 2:
        p, q, s, t = a[0, 0], a[0, 1], a[1, 0], a[1, 1]
        den = p + t - q - s
        x[0] = (t - s) / den
        x[1] = (p - q) / den
        y[0] = (t - q) / den
        y[1] = (p - s) / den
        return True, (p * t - q * s) / den, 1, tol, amax
    return False, 0.0, 2, tol, amax


@nb.njit(cache=True)
def _solve_ws(a, x, y, cx, cy, mx, my, m, b, xs, ys, ii, jj):  # type: ignore[no-untyped-def]
    done, v, code, tol, amax = quick(a, x, y)
    if done:
        return v, code, 0
    return _enumerate(a, x, y, tol, amax, cx, cy, mx, my, m, b, xs, ys, ii, jj)


@nb.njit(cache=True)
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
                    feasible, vx = _pass3(a, ii, jj, tol, thresh, xs, ys)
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


@nb.njit(cache=True, inline="always")
def _kernel_side(a, ii, jj, k, m, b, z, thresh, row):  # type: ignore[no-untyped-def]
    """Solve one player's indifference system on the kernel ``a[I, J]`` into ``z``.

    Row player (``row``): ``z_I^T a[I, J] = v 1``; column player: ``a[I, J] z_J = v 1``;
    both with ``1^T z = 1``. Returns (ok, v); ok is False when the system is singular or
    ``z`` has a negative entry.
    """
    idx = ii if row else jj
    z[:] = 0.0
    if k == 2:
        p = a[ii[0], jj[0]]
        q = a[ii[0], jj[1]]
        s = a[ii[1], jj[0]]
        t = a[ii[1], jj[1]]
        den = p + t - q - s
        if abs(den) <= thresh:
            return False, 0.0
        if row:
            z0 = (t - s) / den
            z1 = (p - q) / den
        else:
            z0 = (t - q) / den
            z1 = (p - s) / den
        if z0 < -PTOL or z1 < -PTOL:
            return False, 0.0
        z[idx[0]] = z0
        z[idx[1]] = z1
        return True, (p * t - q * s) / den
    for e in range(k):
        for t in range(k):
            m[e, t] = a[ii[t], jj[e]] if row else a[ii[e], jj[t]]
        m[e, k] = -1.0
        b[e] = 0.0
    for t in range(k):
        m[k, t] = 1.0
    m[k, k] = 0.0
    b[k] = 1.0
    if not _gauss(m, b, k + 1, thresh):
        return False, 0.0
    for t in range(k):
        if b[t] < -PTOL:
            return False, 0.0
        z[idx[t]] = b[t]
    return True, b[k]


@nb.njit(cache=True)
def _pass2(a, i0, i1, j0, j1, tol, thresh, xs, ys):  # type: ignore[no-untyped-def]
    """Closed-form 2x2 kernel ``a[{i0,i1}, {j0,j1}]``; (optimal?, v), strategies in xs, ys."""
    p = a[i0, j0]
    q = a[i0, j1]
    s = a[i1, j0]
    t = a[i1, j1]
    den = p + t - q - s
    if abs(den) <= thresh:
        return False, 0.0
    x0 = (t - s) / den
    x1 = (p - q) / den
    if x0 < -PTOL or x1 < -PTOL:
        return False, 0.0
    y0 = (t - q) / den
    y1 = (p - s) / den
    if y0 < -PTOL or y1 < -PTOL:
        return False, 0.0
    v = (p * t - q * s) / den
    r, c = a.shape
    for j in range(c):
        if x0 * a[i0, j] + x1 * a[i1, j] < v - tol:
            return False, 0.0
    for i in range(r):
        if a[i, j0] * y0 + a[i, j1] * y1 > v + tol:
            return False, 0.0
    xs[:] = 0.0
    ys[:] = 0.0
    xs[i0] = x0
    xs[i1] = x1
    ys[j0] = y0
    ys[j1] = y1
    return True, v


@nb.njit(cache=True)
def _pass3(a, ii, jj, tol, thresh, xs, ys):  # type: ignore[no-untyped-def]
    """3x3 kernel by the Shapley-Snow formulas (adjugate); (optimal?, v)."""
    i0, i1, i2 = ii[0], ii[1], ii[2]
    j0, j1, j2 = jj[0], jj[1], jj[2]
    m00, m01, m02 = a[i0, j0], a[i0, j1], a[i0, j2]
    m10, m11, m12 = a[i1, j0], a[i1, j1], a[i1, j2]
    m20, m21, m22 = a[i2, j0], a[i2, j1], a[i2, j2]
    # adjugate (transpose of the cofactor matrix)
    c00 = m11 * m22 - m12 * m21
    c01 = m02 * m21 - m01 * m22
    c02 = m01 * m12 - m02 * m11
    c10 = m12 * m20 - m10 * m22
    c11 = m00 * m22 - m02 * m20
    c12 = m02 * m10 - m00 * m12
    c20 = m10 * m21 - m11 * m20
    c21 = m01 * m20 - m00 * m21
    c22 = m00 * m11 - m01 * m10
    # x ~ 1^T adj (column sums), y ~ adj 1 (row sums)
    x0 = c00 + c10 + c20
    x1 = c01 + c11 + c21
    x2 = c02 + c12 + c22
    den = x0 + x1 + x2
    if abs(den) <= thresh * max(1.0, abs(m00) + abs(m11) + abs(m22)):
        return False, 0.0
    x0 /= den
    x1 /= den
    x2 /= den
    if x0 < -PTOL or x1 < -PTOL or x2 < -PTOL:
        return False, 0.0
    y0 = (c00 + c01 + c02) / den
    y1 = (c10 + c11 + c12) / den
    y2 = (c20 + c21 + c22) / den
    if y0 < -PTOL or y1 < -PTOL or y2 < -PTOL:
        return False, 0.0
    v = (m00 * c00 + m01 * c10 + m02 * c20) / den
    r, c = a.shape
    for j in range(c):
        if x0 * a[i0, j] + x1 * a[i1, j] + x2 * a[i2, j] < v - tol:
            return False, 0.0
    for i in range(r):
        if a[i, j0] * y0 + a[i, j1] * y1 + a[i, j2] * y2 > v + tol:
            return False, 0.0
    xs[:] = 0.0
    ys[:] = 0.0
    xs[i0] = x0
    xs[i1] = x1
    xs[i2] = x2
    ys[j0] = y0
    ys[j1] = y1
    ys[j2] = y2
    return True, v


@nb.njit(cache=True)
def _general(a, ii, jj, k, m, b, xs, ys, tol, thresh):  # type: ignore[no-untyped-def]
    """A k x k kernel by Gaussian elimination; (optimal?, v), strategies in xs, ys."""
    r, c = a.shape
    feasible, vx = _kernel_side(a, ii, jj, k, m, b, xs, thresh, True)
    if not feasible:
        return False, 0.0
    for j in range(c):
        s = 0.0
        for i in range(r):
            s += xs[i] * a[i, j]
        if s < vx - tol:
            return False, 0.0
    feasible, vy = _kernel_side(a, ii, jj, k, m, b, ys, thresh, False)
    if not feasible or abs(vx - vy) > tol:
        return False, 0.0
    for i in range(r):
        s = 0.0
        for j in range(c):
            s += a[i, j] * ys[j]
        if s > vx + tol:
            return False, 0.0
    return True, vx


@nb.njit(cache=True)
def _ncomb(n: int, k: int) -> int:
    out = 1
    for t in range(k):
        out = out * (n - t) // (t + 1)
    return out


@nb.njit(cache=True, inline="always")
def _mask(z: np.ndarray) -> int:
    m = 0
    for i in range(z.shape[0]):
        if z[i] > 0.0:
            m |= 1 << i
    return m


@nb.njit(cache=True, inline="always")
def _certified(
    a: np.ndarray,
    xs: np.ndarray,
    ys: np.ndarray,
    v: float,
    tol: float,
    ii: np.ndarray,
    jj: np.ndarray,
    k: int,
) -> bool:
    """True if the pair is strictly complementary with full supports ``I, J`` (unique)."""
    r, c = a.shape
    for t in range(k):
        if xs[ii[t]] <= PTOL or ys[jj[t]] <= PTOL:
            return False
    for j in range(c):
        if ys[j] > 0.0:
            continue
        s = 0.0
        for i in range(r):
            s += xs[i] * a[i, j]
        if s <= v + tol:
            return False
    for i in range(r):
        if xs[i] > 0.0:
            continue
        s = 0.0
        for j in range(c):
            s += a[i, j] * ys[j]
        if s >= v - tol:
            return False
    return True


@nb.njit(cache=True)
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
            v, meth, st = _enumerate(aw, x, y, tol, amax, cx, cy, mx, my, m, b, xw, yw, ii, jj)
        vs[k] = v
        codes[k] = meth
        status[k] = st
        xmax = 0.0
        for i in range(r):
            xs[k, i] = x[i]
            xmax = max(xmax, x[i])
        ymax = 0.0
        for j in range(c):
            ys[k, j] = y[j]
            ymax = max(ymax, y[j])
        pure[k] = xmax == 1.0 and ymax == 1.0
    return status, pure

"""Compiled kernels of the support enumeration: Shapley-Snow kernels of size 2 (closed
form), 3 (adjugate) and larger (Gaussian elimination), and the checks on their solutions.

Each ``_pass*`` / ``_general`` function returns ``(optimal, v)`` and, when optimal, writes
the strategies (zero off the kernel) into ``xs`` and ``ys``.
"""

from __future__ import annotations

import numpy as np

from gutree._jit import compiled
from gutree.games.game import PTOL


@compiled
def _popcount(m: int) -> int:
    n = 0
    while m:
        m &= m - 1
        n += 1
    return n


@compiled
def support_less(a: int, b: int) -> bool:
    """True if support bitmask ``a`` precedes ``b``: smaller size, then lexicographic."""
    pa: int = _popcount(a)
    pb: int = _popcount(b)
    if pa != pb:
        return pa < pb
    d = a ^ b
    if d == 0:
        return False
    low = d & -d
    return (a & low) != 0


@compiled(inline="always")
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


@compiled
def _ncomb(n: int, k: int) -> int:
    out = 1
    for t in range(k):
        out = out * (n - t) // (t + 1)
    return out


@compiled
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


@compiled(inline="always")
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


@compiled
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


@compiled
def _pass3(a, i0, i1, i2, j0, j1, j2, tol, thresh, xs, ys):  # type: ignore[no-untyped-def]
    """3x3 kernel by the Shapley-Snow formulas (adjugate); (optimal?, v)."""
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


@compiled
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


@compiled(inline="always")
def _mask(z: np.ndarray) -> int:
    m = 0
    for i in range(z.shape[0]):
        if z[i] > 0.0:
            m |= 1 << i
    return m


@compiled(inline="always")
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
    for t in range(k):
        if xs[ii[t]] <= PTOL or ys[jj[t]] <= PTOL:
            return False
    return bool(_strict_slack(a, xs, ys, v, tol))


@compiled(inline="always")
def _strict_slack(a, x, y, v, tol):  # type: ignore[no-untyped-def]
    """Every strategy outside a support is strictly worse than the value (by > ``tol``):
    the optimal strategies are then unique (strict complementarity)."""
    r, c = a.shape
    for j in range(c):
        if y[j] > 0.0:
            continue
        s = 0.0
        for i in range(r):
            s += x[i] * a[i, j]
        if s <= v + tol:
            return False
    for i in range(r):
        if x[i] > 0.0:
            continue
        s = 0.0
        for j in range(c):
            s += a[i, j] * y[j]
        if s >= v - tol:
            return False
    return True


@compiled
def _certified_k(a, x, y, v, tol, k):  # type: ignore[no-untyped-def]
    """Scalar form of :func:`_certified` for a kernel of size ``k`` written into x, y."""
    r, c = a.shape
    nx = 0
    for i in range(r):
        if x[i] > PTOL:
            nx += 1
    ny = 0
    for j in range(c):
        if y[j] > PTOL:
            ny += 1
    if nx != k or ny != k:
        return False
    return bool(_strict_slack(a, x, y, v, tol))


@compiled(inline="always")
def _normalise(z: np.ndarray) -> None:
    s = 0.0
    for i in range(z.shape[0]):
        if z[i] < PTOL:
            z[i] = 0.0
        s += z[i]
    for i in range(z.shape[0]):
        z[i] /= s


@compiled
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


@compiled
def _finish(a, x, y, tol):  # type: ignore[no-untyped-def]
    _normalise(x)
    _normalise(y)
    ok, v = _regret_ok(a, x, y, tol)
    return ok, v

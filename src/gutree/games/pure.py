"""Saddle-point test and the 2x2 closed form (steps 1-2 of :mod:`gutree.games.small`)."""

from __future__ import annotations

import numpy as np

from gutree._jit import compiled
from gutree.games.game import RTOL


@compiled
def _absmax(a: np.ndarray) -> float:
    r, c = a.shape
    m = 0.0
    for i in range(r):
        for j in range(c):
            m = max(m, abs(a[i, j]))
    return m


@compiled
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


@compiled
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

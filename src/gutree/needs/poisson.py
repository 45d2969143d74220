"""Series and integrals behind the full forms of E and H, summed to a stated tolerance.

The authors stopped their Poisson sums at 99 terms, which loses most of the mass once the
Poisson mean passes about 100. Here a sum stops at the first K whose neglected tail is at
most ``tol`` relative: for ``X ~ Poisson(lam)``, ``sum_{i>K} i P(X=i) = lam P(X >= K)``
(an identity), so K is the smallest integer with ``P(X >= K) <= tol``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

#: Probabilists' Gauss-Hermite rule: exact for polynomial integrands of degree <= 63.
_GH_NODES, _GH_WEIGHTS = np.polynomial.hermite_e.hermegauss(32)
_GH_WEIGHTS = _GH_WEIGHTS / math.sqrt(2.0 * math.pi)


def poisson_terms_needed(lam_max: float, tol: float) -> int:
    """Smallest K with ``P(X >= K) <= tol`` for ``X ~ Poisson(lam_max)`` (at least 1)."""
    if lam_max <= 0.0:
        return 1
    k = max(1, int(lam_max + 5.0 * math.sqrt(lam_max)))
    while special.pdtrc(k - 1, lam_max) > tol:
        k += max(1, int(math.sqrt(lam_max)))
    while k > 1 and special.pdtrc(k - 2, lam_max) <= tol:
        k -= 1
    return k


def poisson_first_moment(lam: ArrayLike, tol: float) -> NDArray[np.float64]:
    """``sum_{i>=1} i * Poisson(i; lam)``, summed term by term to relative tolerance ``tol``.

    Vectorised over the distinct values of ``lam`` (any shape, values >= 0). The exact
    value is ``lam``; this is the full form that the closed form replaces.
    """
    lam_arr = np.asarray(lam, dtype=np.float64)
    if np.any(lam_arr < 0) or not np.all(np.isfinite(lam_arr)):
        raise ValueError("poisson_first_moment: lam must be finite and >= 0")
    uniq, inverse = np.unique(lam_arr, return_inverse=True)
    k_max = poisson_terms_needed(float(uniq.max(initial=0.0)), tol)
    i = np.arange(1, k_max + 1, dtype=np.float64)
    out = np.zeros_like(uniq)
    pos = uniq > 0
    if np.any(pos):
        lp = uniq[pos][:, None]
        log_pmf = i[None, :] * np.log(lp) - lp - special.gammaln(i[None, :] + 1.0)
        out[pos] = np.sum(i[None, :] * np.exp(log_pmf), axis=1)
    return np.asarray(out[inverse].reshape(lam_arr.shape), dtype=np.float64)


def normal_expectation_linear(slope: ArrayLike, mean: ArrayLike) -> NDArray[np.float64]:
    """``integral slope*x * N(x; mean, 1) dx`` by 32-point Gauss-Hermite quadrature.

    The rule is exact for polynomial integrands up to degree 63, so for the paper's linear
    ``e_d(x) = b11*x`` the only error is rounding.
    """
    s = np.asarray(slope, dtype=np.float64)
    mu = np.asarray(mean, dtype=np.float64)
    x = mu[..., None] + _GH_NODES
    val = np.sum(_GH_WEIGHTS * (s[..., None] * x), axis=-1)
    return np.asarray(val, dtype=np.float64)

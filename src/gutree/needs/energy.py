"""Level 2: the expected energy cost E (paper eqs. "expected_energy_cost" and its
simplified form "s_expected_energy_cost").

Full form::

    E = b0 + b1 * int (n-m) e_d(x) p_d(x, d) dx
           + b2 * ( sum_i n e_a(i, f) p(i; m phi_m) - sum_j m e_a(j, q) p(j; n phi_e) )
           + b3 * sum_w n e_c(w) p(w; d/v)

with ``e_d(x) = b11 x``, ``e_a(x, y) = b12 x y`` (b12 = 1 on the explorers' attacks and 3
on the aliens'), ``e_c(x) = b13 x``, p_d the unit-variance Normal density around d and p
the Poisson pmf. Closed form (the exact limit)::

    E = b0 + b1 b11 (n-m) d + b2 n m (b12e f phi_m - b12a q phi_e) + b3 b13 n d / v
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gutree.needs.config import NeedsConfig
from gutree.needs.poisson import normal_expectation_linear, poisson_first_moment


def energy_cost_closed(
    d: ArrayLike, f: ArrayLike, q: ArrayLike, n: ArrayLike, m: ArrayLike, config: NeedsConfig
) -> NDArray[np.float64]:
    """Closed-form E, elementwise over broadcastable ``d, f, q, n, m``."""
    c = config
    d_ = np.asarray(d, dtype=np.float64)
    n_ = np.asarray(n, dtype=np.float64)
    m_ = np.asarray(m, dtype=np.float64)
    attack = (
        c.b12_explorer * np.asarray(f) * c.phi_alien - c.b12_alien * np.asarray(q) * c.phi_explorer
    )
    e = (
        c.b0
        + c.b1 * c.b11 * (n_ - m_) * d_
        + c.b2 * n_ * m_ * attack
        + c.b3 * c.b13 * n_ * d_ / c.speed
    )
    return np.asarray(e, dtype=np.float64)


def energy_cost_full(
    d: ArrayLike, f: ArrayLike, q: ArrayLike, n: ArrayLike, m: ArrayLike, config: NeedsConfig
) -> NDArray[np.float64]:
    """Full-form E: Gauss-Hermite integral and Poisson sums to ``config.poisson_tol``."""
    c = config
    d_, f_, q_, n_, m_ = np.broadcast_arrays(
        *(np.asarray(v, dtype=np.float64) for v in (d, f, q, n, m))
    )
    if np.any(d_ < 0):
        raise ValueError("energy_cost_full: d must be >= 0")
    moving = normal_expectation_linear(c.b11 * (n_ - m_), d_)
    hits_on_aliens = poisson_first_moment(m_ * c.phi_alien, c.poisson_tol)
    hits_on_explorers = poisson_first_moment(n_ * c.phi_explorer, c.poisson_tol)
    attack = n_ * c.b12_explorer * f_ * hits_on_aliens - m_ * c.b12_alien * q_ * hits_on_explorers
    comm = n_ * c.b13 * poisson_first_moment(d_ / c.speed, c.poisson_tol)
    e = c.b0 + c.b1 * moving + c.b2 * attack + c.b3 * comm
    return np.asarray(e, dtype=np.float64)


def energy_cost(
    d: ArrayLike, f: ArrayLike, q: ArrayLike, n: ArrayLike, m: ArrayLike, config: NeedsConfig
) -> NDArray[np.float64]:
    """E in the form ``config.utility_form`` selects."""
    if config.utility_form == "full":
        return energy_cost_full(d, f, q, n, m, config)
    return energy_cost_closed(d, f, q, n, m, config)

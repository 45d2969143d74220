"""Level 3: the expected HP cost H (paper eqs. "expected_HP_cost" and its simplified form
"s_expected_HP_cost").

Full form::

    H = c0 + c1 * ( sum_i k h_e(t_e, r_e, i) p(i; phi_m) - sum_j g h_m(t_m, r_m, j) p(j; phi_e) )

with ``h(x, y, z) = rho z (x + y)`` (rho = 3 on the explorers' term, 1 on the aliens').
Closed form (the exact limit; with the energy ability model ``t + r = e (gamma + delta)``,
the paper's printed form)::

    H = c0 + c1 [ rho_e k phi_m (t_e + r_e) - rho_a g phi_e (t_m + r_m) ]

``k`` here is the effective group factor: the number of explorer groups times the
per-group area scale of ``docs/reference.md`` (:func:`area_scale`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gutree.needs.config import NeedsConfig
from gutree.needs.poisson import poisson_first_moment
from gutree.needs.winning import band_index


def area_scale(groups: ArrayLike, ratio: ArrayLike, config: NeedsConfig) -> NDArray[np.float64]:
    """Per-group area scale for ``groups`` in {1, 2, 3} at ratio m/n (broadcast)."""
    g = np.asarray(groups, dtype=np.intp)
    if np.any((g < 1) | (g > 3)):
        raise ValueError("area_scale: groups must be 1, 2 or 3")
    bands = np.asarray(config.area_bands, dtype=np.float64)
    idx = band_index(ratio, bands[:, 0])
    idx, g = np.broadcast_arrays(idx, g)
    return np.asarray(bands[idx, g], dtype=np.float64)


def hp_cost_closed(
    k: ArrayLike,
    tr_e: ArrayLike,
    g: ArrayLike,
    tr_m: ArrayLike,
    config: NeedsConfig,
) -> NDArray[np.float64]:
    """Closed-form H; ``tr_e = t_e + r_e`` and ``tr_m = t_m + r_m`` of the level-2 targets."""
    c = config
    h = c.c0 + c.c1 * (
        c.rho_explorer * np.asarray(k, dtype=np.float64) * c.phi_alien * np.asarray(tr_e)
        - c.rho_alien * np.asarray(g, dtype=np.float64) * c.phi_explorer * np.asarray(tr_m)
    )
    return np.asarray(h, dtype=np.float64)


def hp_cost_full(
    k: ArrayLike,
    tr_e: ArrayLike,
    g: ArrayLike,
    tr_m: ArrayLike,
    config: NeedsConfig,
) -> NDArray[np.float64]:
    """Full-form H: the two Poisson sums to ``config.poisson_tol``."""
    c = config
    k_, tre, g_, trm = np.broadcast_arrays(
        *(np.asarray(v, dtype=np.float64) for v in (k, tr_e, g, tr_m))
    )
    hits_by_aliens = poisson_first_moment(np.full(k_.shape, c.phi_alien), c.poisson_tol)
    hits_by_explorers = poisson_first_moment(np.full(k_.shape, c.phi_explorer), c.poisson_tol)
    h = c.c0 + c.c1 * (
        k_ * c.rho_explorer * tre * hits_by_aliens - g_ * c.rho_alien * trm * hits_by_explorers
    )
    return np.asarray(h, dtype=np.float64)


def hp_cost(
    k: ArrayLike, tr_e: ArrayLike, g: ArrayLike, tr_m: ArrayLike, config: NeedsConfig
) -> NDArray[np.float64]:
    """H in the form ``config.utility_form`` selects."""
    if config.utility_form == "full":
        return hp_cost_full(k, tr_e, g, tr_m, config)
    return hp_cost_closed(k, tr_e, g, tr_m, config)

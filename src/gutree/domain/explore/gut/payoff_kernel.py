"""The closed-form payoffs of the Explore GUT's levels 2 and 3, compiled.

:class:`~gutree.domain.explore.gut.levels._Whom` and ``_How`` call these for
``NeedsConfig.utility_form == "closed"`` (the default): one call a level and batch in
place of about a dozen numpy operations on small arrays. Each entry is computed with the
float operations of the array expressions written in their docstrings, in the same order
(Python evaluates ``a * b * x`` as ``(a * b) * x``), so the payoffs are the same bit for
bit.
"""

from __future__ import annotations

import numpy as np

from gutree._jit import compiled

__all__ = ["how_payoffs", "whom_payoffs"]


@compiled
def whom_payoffs(  # type: ignore[no-untyped-def]
    n, m, d, q, f0, fmod, b0, b1b11, b3b13, speed, b2, fe, qe, sign,
):  # fmt: skip
    """``(B, U, 3, 3)``: ``sign * E`` with ``E = b0 + slope d + nm (fe f - qe q)``, where
    ``f = f0 * fmod[u]``, ``slope = b1b11 (n - m) + b3b13 n / speed`` and ``nm = b2 n m``
    (``b1b11 = b1 * b11``, ``b3b13 = b3 * b13``: the array code's first products)."""
    batch, units = n.shape[0], fmod.shape[0]
    out = np.empty((batch, units, 3, 3))
    for b in range(batch):
        slope = b1b11 * (n[b] - m[b]) + b3b13 * n[b] / speed
        nm = b2 * n[b] * m[b]
        for u in range(units):
            unit_f = f0[b] * fmod[u]
            for r in range(3):
                attack = fe * unit_f - qe * q[b, r]
                hit = nm * attack
                for k in range(3):
                    out[b, u, r, k] = sign * (b0 + slope * d[b, r, k] + hit)
    return out


@compiled
def how_payoffs(tr_m, tr_e, rows, cols, k_eff, g, ke, ga, c0):  # type: ignore[no-untyped-def]
    """``(B, U, 3, 2)``: ``(ke tr_e[b, cols[u]]) k_eff[b, r] - (ga tr_m[b, rows[u]]) g[b,
    k]``, plus ``c0`` (the signed ``c0``) when it is not 0; ``rows``/``cols``: each unit's
    level-2 choice (the explorers' and the aliens' target rule)."""
    batch, units = tr_m.shape[0], rows.shape[0]
    out = np.empty((batch, units, 3, 2))
    for b in range(batch):
        for u in range(units):
            e_side = ke * tr_e[b, cols[u]]
            a_side = ga * tr_m[b, rows[u]]
            for r in range(3):
                explorers = e_side * k_eff[b, r]
                for k in range(2):
                    x = explorers - a_side * g[b, k]
                    out[b, u, r, k] = x + c0 if c0 != 0.0 else x
    return out

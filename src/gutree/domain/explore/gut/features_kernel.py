"""Compiled (numba) kernel of :func:`gutree.domain.explore.gut.features.explore_features`.

One pass over each padded state, as named steps: the abilities (:func:`abilities`), the
level-1 W matrix (:func:`level1_w`, the same formula as
:func:`gutree.needs.winning.level1_matrix`, which the tests use as its oracle), the
distances (:func:`distances`), the explorers' rankings of the aliens
(:func:`explorer_rankings`, through :func:`gutree.domain.explore.targeting.ranking`, or
:func:`merged_ranking` for the decision model ``"authors-code"``),
the aliens' rules over the explorers (:func:`alien_picks`, through
:func:`~gutree.domain.explore.targeting.first_ranked`) and the level-2/3 inputs
(:func:`level23_inputs`). Loops are compiled; no Python loop runs over agents or units.

The scalar settings reach the kernel as one float vector named once: :class:`Needs`
lists its fields, :data:`NEEDS` their places (read as ``v[N.a1]``, a constant for numba;
the same approach as :mod:`gutree.domain.explore.sim.params`); :func:`pack_needs` fills
it from a :class:`~gutree.needs.config.NeedsConfig`.

**Keys of the rankings** (see :mod:`gutree.domain.explore.targeting`): the explorers rank
the aliens by the mean Euclidean distance to the known explorers and by the attack
ability ``t = gamma * e``; each alien's own nearest explorer is by Euclidean distance.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.targeting import (
    GUT_RULES,
    HIGHEST,
    LOWEST,
    NEAREST,
    RULES,
    first_ranked,
    ranking,
)
from gutree.needs.config import NeedsConfig

#: ``NeedsConfig.w_rule`` values, in code order (a rule's code is its index).
W_RULES = ("normalise", "squash", "clip", "raw")
W_NORMALISE, W_SQUASH, W_CLIP, W_RAW = range(len(W_RULES))
#: The codes of the explorers' rules, in the order of ``alien_rank`` (level-2 rows).
RANKED_RULES = tuple(RULES.index(rule) for rule in GUT_RULES)


class Needs(NamedTuple):
    """The kernel's scalar settings (floats; flags are 0 / 1, ``w_rule`` a code)."""

    explorer_gamma: float
    explorer_delta: float
    alien_gamma: float
    alien_delta: float
    a1: float
    distance_scale: float
    w_rule: float
    pooled: float
    #: 1 when defence is ``delta * hp`` (``ability_model == "energy-hp"``), else 0
    defence_by_hp: float
    #: 1 when the explorers' "nearest" and "lowest" lists are one list (the decision
    #: model ``"authors-code"``, :func:`merged_ranking`), else 0
    merged_lists: float


#: Index of each :class:`Needs` field in the kernel's vector.
NEEDS = Needs(*range(len(Needs._fields)))
N = NEEDS


def pack_needs(c: NeedsConfig, merged_lists: bool = False) -> np.ndarray:
    """The kernel's settings vector of ``c`` (order: :class:`Needs`); ``merged_lists``
    ranks "nearest" as "lowest" (:func:`merged_ranking`)."""
    return np.array(
        [c.explorer_gamma, c.explorer_delta, c.alien_gamma, c.alien_delta, c.a1,
         c.distance_scale, W_RULES.index(c.w_rule), c.pooled,
         c.ability_model == "energy-hp", merged_lists],
        dtype=np.float64,
    )  # fmt: skip


@compiled
def band(ratio, bands):  # type: ignore[no-untyped-def]
    """The first band whose upper bound (column 0) is >= ``ratio`` (the last if none)."""
    for i in range(bands.shape[0]):
        if ratio <= bands[i, 0]:
            return i
    return int(bands.shape[0]) - 1


@compiled
def abilities(mask, energy, hp, cost, b, gamma, delta, by_hp, t, r, h):  # type: ignore[no-untyped-def]
    """One side of state ``b``: attack ``t = gamma * e``, defence ``r = delta * (hp or
    e)`` and HP ``h`` of the present units (left-aligned). Returns their count and the
    sums (in index order) of ``t``, ``r`` and the unit attack costs."""
    k = 0
    sum_t, sum_r, sum_c = 0.0, 0.0, 0.0
    for i in range(mask.shape[1]):
        if mask[b, i]:
            k += 1
            t[i] = gamma * energy[b, i]
            r[i] = delta * (hp[b, i] if by_hp else energy[b, i])
            h[i] = hp[b, i]
            sum_t += t[i]
            sum_r += r[i]
            sum_c += cost[b, i]
    return k, sum_t, sum_r, sum_c


@compiled
def w_entry(num, den, ratio, w_rule):  # type: ignore[no-untyped-def]
    """One member's W, ``(num / den) ** (m/n)``, squashed or clipped by ``w_rule``."""
    wi = (num / den) ** ratio
    if w_rule == W_SQUASH:
        wi = wi / (1.0 + wi)
    elif w_rule == W_CLIP:
        wi = min(wi, 1.0)
    return wi


@compiled
def level1_w(w, b, t_e, r_e, n, pooled_e, alien_means, ratio, w_bands, scales, v):  # type: ignore[no-untyped-def]
    """Fill ``w[b] (2, 2)``, the team's W per (explorers', aliens') Attack/Defend: the
    mean over members (or over the one pooled member ``pooled_e = (t, r)``) against the
    aliens' mean abilities ``alien_means = (t, r)``, normalised by its peak under
    ``"normalise"``. Returns False if the aliens' abilities are 0 (W undefined)."""
    a1, w_rule, pooled = v[N.a1], int(v[N.w_rule]), v[N.pooled] != 0.0
    wb = band(ratio, w_bands)
    a2, a3, a4, a5 = w_bands[wb, 1], w_bands[wb, 2], w_bands[wb, 3], w_bands[wb, 4]
    tm, rm = alien_means
    count = 1 if pooled else n
    peak = 0.0
    for gg in range(2):
        for kk in range(2):
            den = a4 * scales[kk, 0] * tm + a5 * scales[kk, 1] * rm
            if not den > 0.0:
                return False
            total = 0.0
            for i in range(count):
                te = pooled_e[0] if pooled else t_e[i]
                re = pooled_e[1] if pooled else r_e[i]
                num = a1 * (a2 * scales[gg, 0] * te + a3 * scales[gg, 1] * re)
                total += w_entry(num, den, ratio, w_rule)
            w[b, gg, kk] = total / count
            peak = max(peak, w[b, gg, kk])
    if w_rule == W_NORMALISE and peak > 1.0:
        for gg in range(2):
            for kk in range(2):
                w[b, gg, kk] /= peak
    return True


@compiled
def distances(exy, axy, b, n, m, dist):  # type: ignore[no-untyped-def]
    """``dist[i, j]``: Euclidean distance from explorer i to alien j in state ``b``."""
    for i in range(n):
        for j in range(m):
            dx = exy[b, i, 0] - axy[b, j, 0]
            dy = exy[b, i, 1] - axy[b, j, 1]
            dist[i, j] = math.sqrt(dx * dx + dy * dy)


@compiled
def merged_ranking(mean_d, t_a, h_a, m, keys, order):  # type: ignore[no-untyped-def]
    """The authors' code's one candidate list for "nearest" and "lowest ability": the
    aliens ranked by mean distance (the "nearest" sort), then re-sorted, stably, by
    attack ability ``t = gamma * e`` (the "lowest" sort, the last one). So the order is
    ascending ``t``, ties by ascending mean distance, then by index; padded aliens last.
    Writes it into ``order``; ``keys`` is scratch."""
    ranking(NEAREST, mean_d, t_a, h_a, m, keys, order)
    size = order.shape[0]
    for p in range(size):
        keys[p] = t_a[order[p]] if order[p] < m else np.inf
    for p in range(1, size):  # insertion sort, strict >: equal keys keep their order
        key, j, q = keys[p], order[p], p
        while q > 0 and keys[q - 1] > key:
            keys[q] = keys[q - 1]
            order[q] = order[q - 1]
            q -= 1
        keys[q] = key
        order[q] = j


@compiled
def explorer_rankings(dist, n, m, t_a, h_a, mean_d, keys, order, alien_rank, b, merged):  # type: ignore[no-untyped-def]
    """``alien_rank[b, r]``: the aliens ranked by the explorers' rule ``RANKED_RULES[r]``
    as a team (padded aliens last); with ``merged``, the "nearest" and "lowest" rows are
    both :func:`merged_ranking`. ``mean_d``, ``keys`` and ``order`` are scratch."""
    for j in range(m):
        s = 0.0
        for i in range(n):
            s += dist[i, j]
        mean_d[j] = s / n
    for r in range(len(RANKED_RULES)):
        if merged and (RANKED_RULES[r] == NEAREST or RANKED_RULES[r] == LOWEST):
            merged_ranking(mean_d, t_a, h_a, m, keys, order)
        else:
            ranking(RANKED_RULES[r], mean_d, t_a, h_a, m, keys, order)
        for j in range(order.shape[0]):
            alien_rank[b, r, j] = order[j]


@compiled
def alien_picks(dist, n, m, t_e, r_e, h_e, term_a, tre):  # type: ignore[no-untyped-def]
    """The aliens' rules over the explorers (Nearest: each alien its own nearest; Lowest /
    Highest attack ability: all the same explorer). Fills, per aliens' rule c,
    ``term_a[c]`` (the sum over aliens of the distance to its target) and ``tre[c]``
    (the targets' t + r, the mean over aliens under Nearest)."""
    # (the distance argument is not read by Lowest / Highest)
    low = first_ranked(LOWEST, t_e, t_e, h_e, n)
    high = first_ranked(HIGHEST, t_e, t_e, h_e, n)
    term_a[:] = 0.0
    tre[:] = 0.0
    for j in range(m):
        near = first_ranked(NEAREST, dist[:, j], t_e, h_e, n)
        term_a[0] += dist[near, j]
        term_a[1] += dist[low, j]
        term_a[2] += dist[high, j]
        tre[0] += t_e[near] + r_e[near]
    tre[0] /= m
    tre[1] = t_e[low] + r_e[low]
    tre[2] = t_e[high] + r_e[high]


@compiled
def level23_inputs(  # type: ignore[no-untyped-def]
    b, dist, n, m, alien_rank, term_a, tre, t_a, r_a, cost_a, dscale, d, q, tr_m, tr_e,
):  # fmt: skip
    """Per explorers' rule r (its first-ranked alien ``top``): ``d[b, r, c]`` the mean
    distance of the n + m selected pairs (x ``distance_scale``), ``q[b, r]`` the unit
    attack cost of ``top``, ``tr_m[b, r]`` its t + r, ``tr_e[b, r]`` the aliens' rule
    r's ``tre``."""
    for r in range(3):
        top = alien_rank[b, r, 0]
        term_e = 0.0
        for i in range(n):
            term_e += dist[i, top]
        for c in range(3):
            d[b, r, c] = (term_e + term_a[c]) * dscale / (n + m)
        q[b, r] = cost_a[b, top]
        tr_m[b, r] = t_a[top] + r_a[top]
        tr_e[b, r] = tre[r]


@compiled
def new_outputs(bsz, mmax):  # type: ignore[no-untyped-def]
    """The kernel's output arrays, in the order of the returned tuple: ``n, m (B,)``,
    ``w (B, 2, 2)``, ``d (B, 3, 3)``, ``q (B, 3)``, ``f0 (B,)``, ``tr_m, tr_e, k_eff
    (B, 3)``, ``g (B, 2)``, ``alien_rank (B, 3, M)``."""
    return (
        np.empty(bsz), np.empty(bsz), np.empty((bsz, 2, 2)), np.empty((bsz, 3, 3)),
        np.empty((bsz, 3)), np.empty(bsz), np.empty((bsz, 3)), np.empty((bsz, 3)),
        np.empty((bsz, 3)), np.empty((bsz, 2)), np.empty((bsz, 3, mmax), dtype=np.int64),
    )  # fmt: skip


@compiled
def features_kernel(  # type: ignore[no-untyped-def]
    exy, ehp, een, ecost, emask, axy, ahp, aen, acost, amask, v, w_bands, area_bands, scales,
):  # fmt: skip
    """The features of B states: ``(status, new_outputs(...))``; ``status`` is 0, or
    names a state without alien (``-(b + 1)``) or with aliens of zero ability
    (``-(B + b + 1)``).

    Arrays are passed one by one and the steps index state ``b`` themselves: numba's
    dispatcher types a plain array argument on its fast path (a tuple field by field),
    and every row view taken in the loop would cost a reference-count update.
    """
    bsz, nmax = emask.shape
    mmax = amask.shape[1]
    out = new_outputs(bsz, mmax)
    n_out, m_out, w, d, q, f0, tr_m, tr_e, k_eff, g, alien_rank = out
    t_e, r_e, h_e = np.zeros(nmax), np.zeros(nmax), np.zeros(nmax)
    t_a, r_a, h_a = np.zeros(mmax), np.zeros(mmax), np.zeros(mmax)
    dist, mean_d, keys = np.zeros((nmax, mmax)), np.zeros(mmax), np.zeros(mmax)
    order = np.zeros(mmax, dtype=np.int64)
    term_a, tre = np.zeros(3), np.zeros(3)
    by_hp = v[N.defence_by_hp] != 0.0
    merged = v[N.merged_lists] != 0.0
    for b in range(bsz):
        n, st_e, sr_e, sc_e = abilities(emask, een, ehp, ecost, b, v[N.explorer_gamma],
                                        v[N.explorer_delta], by_hp, t_e, r_e, h_e)  # fmt: skip
        m, st_a, sr_a, _ = abilities(amask, aen, ahp, acost, b, v[N.alien_gamma],
                                     v[N.alien_delta], by_hp, t_a, r_a, h_a)  # fmt: skip
        if m == 0:
            return -(b + 1), out
        n_out[b], m_out[b], f0[b] = n, m, sc_e / n
        ratio = m / n
        ok = level1_w(w, b, t_e, r_e, n, (st_e / n, sr_e / n), (st_a / m, sr_a / m), ratio,
                      w_bands, scales, v)  # fmt: skip
        if not ok:
            return -(bsz + b + 1), out
        distances(exy, axy, b, n, m, dist)
        explorer_rankings(dist, n, m, t_a, h_a, mean_d, keys, order, alien_rank, b, merged)
        alien_picks(dist, n, m, t_e, r_e, h_e, term_a, tre)
        level23_inputs(b, dist, n, m, alien_rank, term_a, tre, t_a, r_a, acost,
                       v[N.distance_scale], d, q, tr_m, tr_e)  # fmt: skip
        ab = band(ratio, area_bands)
        for k in range(3):
            k_eff[b, k] = (k + 1) * area_bands[ab, k + 1]
        g[b, 0] = m
        g[b, 1] = 1.0
    return 0, out

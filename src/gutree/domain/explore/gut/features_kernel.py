"""Compiled (numba) kernel of :func:`gutree.domain.explore.features.explore_features`.

One pass over each padded state: abilities, the level-1 W matrix (the same formula as
:func:`gutree.needs.winning.level1_matrix`, which the tests use as its oracle), the
distances, the targeting rules and the level-2/3 inputs. Loops are compiled; no Python
loop runs over agents or units.
"""

from __future__ import annotations

import math

import numpy as np

from gutree._jit import compiled

W_RULES = ("normalise", "squash", "clip", "raw")


@compiled
def _band(ratio: float, uppers: np.ndarray) -> int:
    for i in range(uppers.shape[0]):
        if ratio <= uppers[i]:
            return i
    return int(uppers.shape[0]) - 1


@compiled
def features_kernel(  # type: ignore[no-untyped-def]
    exy,
    ehp,
    een,
    ecost,
    emask,
    axy,
    ahp,
    aen,
    acost,
    amask,
    coef,
    w_bands,
    area_bands,
    scales,
    w_rule,
    pooled,
    use_hp,
    w,
    d,
    q,
    f0,
    tr_m,
    tr_e,
    k_eff,
    g,
    n_out,
    m_out,
    alien_rank,
):
    """Fill the output arrays in place; returns 0, or the index of a state without alien
    (as ``-(b + 1)``) or with aliens of zero ability (as ``-(B + b + 1)``)."""
    gam_e, del_e, gam_a, del_a, a1, dscale = coef[0], coef[1], coef[2], coef[3], coef[4], coef[5]
    bsz, nmax = emask.shape
    mmax = amask.shape[1]
    t_e = np.zeros(nmax)
    r_e = np.zeros(nmax)
    t_a = np.zeros(mmax)
    r_a = np.zeros(mmax)
    dist = np.zeros((nmax, mmax))
    keys = np.zeros(mmax)
    for b in range(bsz):
        n = 0
        m = 0
        cost = 0.0
        for i in range(nmax):
            if emask[b, i]:
                n += 1
                t_e[i] = gam_e * een[b, i]
                r_e[i] = del_e * (ehp[b, i] if use_hp else een[b, i])
                cost += ecost[b, i]
        tm = 0.0
        rm = 0.0
        for j in range(mmax):
            if amask[b, j]:
                m += 1
                t_a[j] = gam_a * aen[b, j]
                r_a[j] = del_a * (ahp[b, j] if use_hp else aen[b, j])
                tm += t_a[j]
                rm += r_a[j]
        if m == 0:
            return -(b + 1)
        tm /= m
        rm /= m
        n_out[b] = n
        m_out[b] = m
        f0[b] = cost / n
        ratio = m / n
        # level 1: W per (g, k), mean over members (or pooled)
        wb = _band(ratio, w_bands[:, 0])
        a2, a3, a4, a5 = w_bands[wb, 1], w_bands[wb, 2], w_bands[wb, 3], w_bands[wb, 4]
        pt = 0.0
        pr = 0.0
        for i in range(n):
            pt += t_e[i]
            pr += r_e[i]
        pt /= n
        pr /= n
        peak = 0.0
        for gg in range(2):
            for kk in range(2):
                den = a4 * scales[kk, 0] * tm + a5 * scales[kk, 1] * rm
                if not den > 0.0:
                    return -(bsz + b + 1)
                total = 0.0
                count = 1 if pooled else n
                for i in range(count):
                    te = pt if pooled else t_e[i]
                    re = pr if pooled else r_e[i]
                    num = a1 * (a2 * scales[gg, 0] * te + a3 * scales[gg, 1] * re)
                    wi = (num / den) ** ratio
                    if w_rule == 1:
                        wi = wi / (1.0 + wi)
                    elif w_rule == 2:
                        wi = min(wi, 1.0)
                    total += wi
                w[b, gg, kk] = total / count
                peak = max(peak, w[b, gg, kk])
        if w_rule == 0 and peak > 1.0:
            for gg in range(2):
                for kk in range(2):
                    w[b, gg, kk] /= peak
        # distances
        for i in range(n):
            for j in range(m):
                dx = exy[b, i, 0] - axy[b, j, 0]
                dy = exy[b, i, 1] - axy[b, j, 1]
                dist[i, j] = math.sqrt(dx * dx + dy * dy)
        # explorers' rules over aliens (stable ranking; padded aliens last)
        for r in range(3):
            for j in range(mmax):
                if j >= m:
                    keys[j] = np.inf
                elif r == 0:
                    s = 0.0
                    for i in range(n):
                        s += dist[i, j]
                    keys[j] = s / n
                elif r == 1:
                    keys[j] = t_a[j]
                else:
                    keys[j] = -t_a[j]
            order = np.argsort(keys, kind="mergesort")
            for j in range(mmax):
                alien_rank[b, r, j] = order[j]
        # aliens' rules over explorers: own nearest / lowest / highest attack ability
        low = 0
        high = 0
        for i in range(1, n):
            if t_e[i] < t_e[low]:
                low = i
            if t_e[i] > t_e[high]:
                high = i
        term_a = np.zeros(3)
        tre = np.zeros(3)
        for j in range(m):
            near = 0
            for i in range(1, n):
                if dist[i, j] < dist[near, j]:
                    near = i
            term_a[0] += dist[near, j]
            term_a[1] += dist[low, j]
            term_a[2] += dist[high, j]
            tre[0] += t_e[near] + r_e[near]
        tre[0] /= m
        tre[1] = t_e[low] + r_e[low]
        tre[2] = t_e[high] + r_e[high]
        for r in range(3):
            top = alien_rank[b, r, 0]
            term_e = 0.0
            for i in range(n):
                term_e += dist[i, top]
            for c in range(3):
                d[b, r, c] = (term_e + term_a[c]) * dscale / (n + m)
            q[b, r] = acost[b, top]
            tr_m[b, r] = t_a[top] + r_a[top]
            tr_e[b, r] = tre[r]
        ab = _band(ratio, area_bands[:, 0])
        for k in range(3):
            k_eff[b, k] = (k + 1) * area_bands[ab, k + 1]
        g[b, 0] = m
        g[b, 1] = 1.0
    return 0

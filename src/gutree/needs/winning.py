"""Level 1: the winning probability W (paper eq. "winning_possibility").

``W = (a1 * (a2*t_e + a3*r_e) / (a4*t_m + a5*r_m)) ** (m/n)``, with ``(a2..a5)`` chosen by
the band of m/n, and each side's abilities modulated by its level-1 strategy
(Attack: attack x4/3, defence x2/3; Defend: the reverse).

W above 1 (strong teams) is handled by ``NeedsConfig.w_rule`` (docs/needs.md):

- ``"normalise"`` (default): W is kept as computed; a unit whose largest cell exceeds 1 is
  divided by that cell (:func:`normalise_unit`). A positive scaling of a whole zero-sum
  matrix leaves its equilibrium unchanged, so this keeps every ordering and the exact
  equilibrium of the raw W while the reported values stay in [0, 1].
- ``"squash"``: ``W / (1 + W)`` per member; strictly monotone (no ties) but it changes
  mixed equilibria and values below 1.
- ``"clip"``: ``min(W, 1)`` per member; creates ties among strong cells (like the
  authors' x1000-and-truncate).
- ``"raw"``: no change.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gutree.needs.config import NeedsConfig

#: Level-1 strategy indices (rows for explorers, columns for aliens).
ATTACK, DEFEND = 0, 1


def band_index(ratio: ArrayLike, uppers: ArrayLike) -> NDArray[np.intp]:
    """Index of the band ``(previous upper, upper]`` that holds each ratio m/n."""
    r = np.asarray(ratio, dtype=np.float64)
    u = np.asarray(uppers, dtype=np.float64)
    return np.searchsorted(u, r, side="left").astype(np.intp)


def w_coefficients(ratio: ArrayLike, config: NeedsConfig) -> NDArray[np.float64]:
    """``(..., 4)`` array of ``(a2, a3, a4, a5)`` for each ratio m/n."""
    bands = np.asarray(config.w_bands, dtype=np.float64)
    idx = band_index(ratio, bands[:, 0])
    return np.asarray(bands[idx, 1:], dtype=np.float64)


def strategy_scales(config: NeedsConfig) -> NDArray[np.float64]:
    """``(2, 2)`` array: row = strategy (Attack, Defend), columns = (attack, defence) scale."""
    return np.array([config.attack_scale, config.defend_scale], dtype=np.float64)


def winning_probability(
    t_e: ArrayLike,
    r_e: ArrayLike,
    t_m: ArrayLike,
    r_m: ArrayLike,
    n: ArrayLike,
    m: ArrayLike,
    config: NeedsConfig,
) -> NDArray[np.float64]:
    """Raw W of the paper's formula, elementwise over broadcastable inputs.

    ``t_e, r_e`` are the explorers' (already strategy-modulated) attack and defence
    abilities, ``t_m, r_m`` the aliens', ``n`` and ``m`` the numbers of explorers and
    aliens (m/n selects the coefficient band and is the exponent). Returns finite values
    >= 0; a zero alien ability with a positive numerator is an error.
    """
    n_ = np.asarray(n, dtype=np.float64)
    m_ = np.asarray(m, dtype=np.float64)
    if np.any(n_ <= 0) or np.any(m_ <= 0):
        raise ValueError("winning_probability: n and m must be > 0")
    ratio = m_ / n_
    a = w_coefficients(ratio, config)
    num = config.a1 * (a[..., 0] * np.asarray(t_e) + a[..., 1] * np.asarray(r_e))
    den = a[..., 2] * np.asarray(t_m) + a[..., 3] * np.asarray(r_m)
    if np.any(den <= 0):
        raise ValueError("winning_probability: the aliens' abilities must be > 0")
    if np.any(num < 0):
        raise ValueError("winning_probability: the explorers' abilities must be >= 0")
    w = np.power(num / den, ratio)
    return np.asarray(w, dtype=np.float64)


def apply_member_rule(w: NDArray[np.float64], config: NeedsConfig) -> NDArray[np.float64]:
    """Apply the per-member part of ``w_rule`` (squash, clip) to raw W values."""
    if config.w_rule == "squash":
        return w / (1.0 + w)
    if config.w_rule == "clip":
        return np.minimum(w, 1.0)
    return w


def normalise_unit(u: NDArray[np.float64], config: NeedsConfig) -> NDArray[np.float64]:
    """Apply the unit-level part of ``w_rule`` to ``(..., l, m)`` matrices.

    With ``"normalise"``, each matrix whose largest cell exceeds 1 is divided by it.
    """
    if config.w_rule != "normalise":
        return u
    peak = np.max(u, axis=(-2, -1), keepdims=True)
    return np.asarray(u / np.maximum(peak, 1.0), dtype=np.float64)


def level1_matrix(
    t_e: ArrayLike,
    r_e: ArrayLike,
    mask_e: ArrayLike,
    t_m: ArrayLike,
    r_m: ArrayLike,
    m: ArrayLike,
    config: NeedsConfig,
) -> NDArray[np.float64]:
    """Level-1 payoff matrices ``(B, 2, 2)`` (rows: explorers Attack/Defend; columns: aliens).

    Parameters
    ----------
    t_e, r_e, mask_e
        ``(B, N)`` unmodulated abilities of each known explorer and the padding mask.
    t_m, r_m
        ``(B,)`` aliens' average (unmodulated) abilities, > 0.
    m
        ``(B,)`` number of aliens.

    The team payoff is the mean over members of each member's W (the sum of the paper's
    group-needs equation divided by n: a positive scaling, so the same equilibrium), with
    each member's own abilities against the aliens' averages. With ``pooled=True`` the
    members' abilities are averaged first (an approximation).
    """
    mask = np.asarray(mask_e, dtype=bool)
    te = np.where(mask, np.asarray(t_e, dtype=np.float64), 0.0)
    re = np.where(mask, np.asarray(r_e, dtype=np.float64), 0.0)
    n = mask.sum(axis=-1).astype(np.float64)  # (B,)
    if config.pooled:
        te = (te.sum(-1) / n)[:, None]
        re = (re.sum(-1) / n)[:, None]
    ratio = np.asarray(m, dtype=np.float64) / n
    a = w_coefficients(ratio, config)  # (B, 4)
    s = strategy_scales(config)  # (strategy, ability)
    # numerators (B, g, N) and denominators (B, k); padded members have num = 0 -> W = 0
    num = config.a1 * (
        (a[:, 0, None] * s[None, :, 0])[:, :, None] * te[:, None, :]
        + (a[:, 1, None] * s[None, :, 1])[:, :, None] * re[:, None, :]
    )
    den = (a[:, 2, None] * s[None, :, 0]) * np.asarray(t_m, dtype=np.float64)[:, None] + (
        a[:, 3, None] * s[None, :, 1]
    ) * np.asarray(r_m, dtype=np.float64)[:, None]
    if not np.all(den > 0):
        raise ValueError("level1_matrix: the aliens' average abilities must be > 0")
    w = np.power(num[:, :, None, :] / den[:, None, :, None], ratio[:, None, None, None])
    w = apply_member_rule(w, config)
    team = w.sum(axis=-1) / (1.0 if config.pooled else n[:, None, None])
    return normalise_unit(np.asarray(team, dtype=np.float64), config)

"""Target-ranking rules over a (batched) knowledge summary: pure numpy.

Rules (level 2 of the Explore GUT and the simulator's fallbacks):

- ``"nearest"``: ascending mean Euclidean distance from the seekers to the target;
- ``"lowest"``: ascending attack ability;
- ``"highest"``: descending attack ability;
- ``"lowest-hp"``: ascending HP.

Ties keep the lower index first (stable sort). Padded targets (mask False) rank last.
Unlike the authors' code, "nearest" and "lowest" are two distinct lists.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

RULES: tuple[str, ...] = ("nearest", "lowest", "highest", "lowest-hp")

FloatArray = npt.NDArray[np.float64]


def pairwise_distances(a_xy: npt.ArrayLike, b_xy: npt.ArrayLike) -> FloatArray:
    """``(B, N, M)`` Euclidean distances between ``(B, N, 2)`` and ``(B, M, 2)`` points."""
    a = np.asarray(a_xy, dtype=np.float64)
    b = np.asarray(b_xy, dtype=np.float64)
    diff = a[:, :, None, :] - b[:, None, :, :]
    return np.asarray(np.sqrt(np.sum(diff * diff, axis=-1)), dtype=np.float64)


def rule_keys(
    rule: str,
    distances: npt.ArrayLike,
    seeker_mask: npt.ArrayLike,
    target_attack: npt.ArrayLike,
    target_hp: npt.ArrayLike,
) -> FloatArray:
    """``(B, M)`` sort keys of a rule (smaller ranks first).

    ``distances`` is ``(B, N, M)`` seeker-to-target, ``seeker_mask`` ``(B, N)``.
    """
    if rule == "nearest":
        d = np.asarray(distances, dtype=np.float64)
        sm = np.asarray(seeker_mask, dtype=bool)
        count = np.maximum(sm.sum(axis=1), 1)[:, None]
        return np.asarray(np.where(sm[:, :, None], d, 0.0).sum(axis=1) / count, dtype=np.float64)
    if rule == "lowest":
        return np.asarray(target_attack, dtype=np.float64)
    if rule == "highest":
        return -np.asarray(target_attack, dtype=np.float64)
    if rule == "lowest-hp":
        return np.asarray(target_hp, dtype=np.float64)
    raise ValueError(f"rule: must be one of {RULES}, got {rule!r}")


def rank_targets(
    rule: str,
    distances: npt.ArrayLike,
    seeker_mask: npt.ArrayLike,
    target_attack: npt.ArrayLike,
    target_hp: npt.ArrayLike,
    target_mask: npt.ArrayLike,
) -> npt.NDArray[np.int64]:
    """``(B, M)`` target indices, best first, padded targets last."""
    keys = rule_keys(rule, distances, seeker_mask, target_attack, target_hp)
    keys = np.where(np.asarray(target_mask, dtype=bool), keys, np.inf)
    return np.argsort(keys, axis=1, kind="stable").astype(np.int64)


def rank_targets_single(
    rule: str,
    seeker_xy: npt.ArrayLike,
    target_xy: npt.ArrayLike,
    target_attack: npt.ArrayLike,
    target_hp: npt.ArrayLike,
) -> npt.NDArray[np.int64]:
    """Unbatched :func:`rank_targets`: seekers ``(N, 2)``, targets ``(M, 2)``, ``(M,)``."""
    s = np.asarray(seeker_xy, dtype=np.float64).reshape(1, -1, 2)
    t = np.asarray(target_xy, dtype=np.float64).reshape(1, -1, 2)
    d = pairwise_distances(s, t)
    ones_s = np.ones(s.shape[:2], dtype=bool)
    ones_t = np.ones(t.shape[:2], dtype=bool)
    att = np.asarray(target_attack, dtype=np.float64).reshape(1, -1)
    hp = np.asarray(target_hp, dtype=np.float64).reshape(1, -1)
    return np.asarray(rank_targets(rule, d, ones_s, att, hp, ones_t)[0], dtype=np.int64)


def nearest_each(distances: npt.ArrayLike, target_mask: npt.ArrayLike) -> npt.NDArray[np.int64]:
    """``(B, N)``: each seeker's own nearest present target (ties: lower index)."""
    d = np.asarray(distances, dtype=np.float64)
    tm = np.asarray(target_mask, dtype=bool)
    return np.asarray(np.argmin(np.where(tm[:, None, :], d, np.inf), axis=2), dtype=np.int64)

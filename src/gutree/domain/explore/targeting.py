"""The targeting rules, defined once: their names and codes, and the rankers (plain numpy
and compiled, side by side).

Rules (level 2 of the Explore GUT, the env's targeting actions and the baseline policy):

- ``"nearest"``: ascending distance from the seekers to the target (a team: the mean
  Euclidean distance over the seekers);
- ``"lowest"``: ascending attack ability;
- ``"highest"``: descending attack ability;
- ``"lowest-hp"``: ascending HP.

Ties keep the lower index first (stable sort). Padded targets (mask False) rank last.
Unlike the authors' code, "nearest" and "lowest" are two distinct lists.

A rule's integer code (what compiled code takes) is its index in :data:`RULES`
(:data:`NEAREST`, :data:`LOWEST`, :data:`HIGHEST`, :data:`LOWEST_HP`). The Explore GUT's
level-2 rules are the first three (:data:`GUT_RULES`), so a GUT rule's position is its
code; the env's action table lists all four (``env.spaces.RULE_NAMES`` is :data:`RULES`).

**The rankers.** A rule maps a target's ``(distance, attack, hp)`` to a sort key
(:func:`rule_keys`, batched numpy; :func:`rule_key`, compiled, one target).

- plain (numpy, batched over B states): :func:`rule_keys`, :func:`rank_targets`,
  :func:`rank_targets_single` (the baseline policy), :func:`nearest_each`;
- compiled (numba, one state, no allocation but the sort's): :func:`rule_key`,
  :func:`ranking` (the twin of :func:`rank_targets`), :func:`first_ranked` (the first
  of that ranking, as a scan) and :func:`pick` (one step of such a scan, for callers that
  filter candidates as they go: the env).

``tests/domain/explore/gut/test_targeting.py`` pins the compiled rankers against the plain
ones on random inputs with ties.

**Keys.** The compiled rankers take the key material from the caller, who may pass a
strictly increasing transform of the distance or of the attack ability: the order is the
same, except where the transform rounds two different values to one (then the tie goes to
the lower index). Each caller documents what it passes:

- the Explore GUT (:mod:`gutree.domain.explore.gut.features_kernel`): the mean Euclidean
  distance and the attack ability ``t = gamma * e``, as :func:`rank_targets`;
- the env (:mod:`gutree.domain.explore.env.observations`): the squared distance from the
  one seeker and the energy (one ``gamma`` a side, so the same order up to rounding).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from gutree._jit import compiled

#: The targeting rules, in code order (a rule's code is its index).
RULES: tuple[str, ...] = ("nearest", "lowest", "highest", "lowest-hp")
NEAREST, LOWEST, HIGHEST, LOWEST_HP = range(len(RULES))
#: The Explore GUT's level-2 rules (the explorers' and the aliens'): the first three codes.
GUT_RULES: tuple[str, str, str] = (RULES[NEAREST], RULES[LOWEST], RULES[HIGHEST])

FloatArray = npt.NDArray[np.float64]


def rule_code(rule: str) -> int:
    """The integer code of a rule name (``ValueError`` naming the rules if unknown)."""
    if rule not in RULES:
        raise ValueError(f"rule: must be one of {RULES}, got {rule!r}")
    return RULES.index(rule)


# ---------------------------------------------------------------------------- plain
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
    code = rule_code(rule)
    if code == NEAREST:
        d = np.asarray(distances, dtype=np.float64)
        sm = np.asarray(seeker_mask, dtype=bool)
        count = np.maximum(sm.sum(axis=1), 1)[:, None]
        return np.asarray(np.where(sm[:, :, None], d, 0.0).sum(axis=1) / count, dtype=np.float64)
    if code == LOWEST:
        return np.asarray(target_attack, dtype=np.float64)
    if code == HIGHEST:
        return -np.asarray(target_attack, dtype=np.float64)
    return np.asarray(target_hp, dtype=np.float64)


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


# ------------------------------------------------------------------------- compiled
@compiled
def rule_key(rule: int, distance: float, attack: float, hp: float) -> float:
    """The sort key of one target under rule code ``rule`` (smaller ranks first): the
    compiled :func:`rule_keys` (``distance`` is the caller's distance key)."""
    if rule == NEAREST:
        return distance
    if rule == LOWEST:
        return attack
    if rule == HIGHEST:
        return -attack
    return hp


@compiled
def pick(key: float, best_key: float, best: int, j: int) -> tuple[float, int]:
    """One step of a scan in increasing index order: candidate ``j`` of key ``key`` takes
    the lead only with a strictly smaller key, so ties stay with the lower index (the
    stable sort's first). Returns the new ``(best_key, best)``."""
    if key < best_key:
        return key, j
    return best_key, best


@compiled
def first_ranked(rule, distance, attack, hp, count):  # type: ignore[no-untyped-def]
    """The index of the target ranked first by ``rule`` among targets ``0..count-1``
    (-1 if ``count`` is 0): ``ranking(...)[0]``, as one scan."""
    if count == 0:
        return -1
    best = 0
    best_key = rule_key(rule, distance[0], attack[0], hp[0])
    for j in range(1, count):
        best_key, best = pick(rule_key(rule, distance[j], attack[j], hp[j]), best_key, best, j)
    return best


#: Up to this many targets :func:`ranking` sorts by insertion (no allocation), above it
#: with numpy's stable argsort; both give the one stable order.
INSERTION_MAX = 32


@compiled
def ranking(rule, distance, attack, hp, count, keys, order):  # type: ignore[no-untyped-def]
    """The compiled :func:`rank_targets` of one state: targets ``0..count-1`` are
    present, the rest of ``order``'s length padding (ranked last); ``keys`` is scratch of
    the same length. Writes the target indices, best first, into ``order``.

    The order is the stable one (ties: lower index first), whatever the sort: insertion
    (strict ``>``, so equal keys keep their index order) up to :data:`INSERTION_MAX`
    targets, ``np.argsort(kind="mergesort")`` above.
    """
    size = order.shape[0]
    for j in range(size):
        if j < count:
            keys[j] = rule_key(rule, distance[j], attack[j], hp[j])
        else:
            keys[j] = np.inf
    if size > INSERTION_MAX:
        order[:] = np.argsort(keys[:size], kind="mergesort")
        return
    for j in range(size):
        key = keys[j]
        p = j
        while p > 0 and keys[order[p - 1]] > key:
            order[p] = order[p - 1]
            p -= 1
        order[p] = j


__all__ = [
    "GUT_RULES",
    "HIGHEST",
    "INSERTION_MAX",
    "LOWEST",
    "LOWEST_HP",
    "NEAREST",
    "RULES",
    "first_ranked",
    "nearest_each",
    "pairwise_distances",
    "pick",
    "rank_targets",
    "rank_targets_single",
    "ranking",
    "rule_code",
    "rule_key",
    "rule_keys",
]

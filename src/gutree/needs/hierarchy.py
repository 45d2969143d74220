"""The needs hierarchy: safety and basic needs expectations and the gating rule.

Paper (Robot Needs Hierarchy): ``N_s = sum_i W_i P(W_i | P, C)`` (safety) and
``N_b = sum_i W_i P(W_i | P, C, N_s)`` (basic), each a weighted sum of behaviour weights
and their probabilities; a higher level counts only once the lower levels are met (the
constraint ``N_t >= n_te`` of the problem statement). In the Explore domain the paper
implements the first two levels with HP (safety) and energy (basic).

gutree's Explore instance (docs/needs.md): one behaviour per level with weight 1 and
probability the fraction left, ``N_s = hp / hp_max`` and ``N_b = energy / energy_max``
(the latter counted only when the safety need is met). An explorer whose safety need is
unmet (``N_s < safety_threshold``) retreats; one whose basic need is unmet defends; only
an explorer with both met follows the tree (teaming needs).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gutree.needs.config import NeedsConfig

NeedsLevel = Literal["safety-unmet", "basic-unmet", "met"]
#: Integer codes of :func:`needs_levels`.
#: jit-folded: policies.orders._gate compares a level with these codes.
SAFETY_UNMET, BASIC_UNMET, MET = 0, 1, 2
LEVEL_NAMES: tuple[NeedsLevel, ...] = ("safety-unmet", "basic-unmet", "met")
#: The formation a gated explorer takes whatever the tree says.
GATED_FORMATION: dict[int, str] = {SAFETY_UNMET: "retreat", BASIC_UNMET: "defend"}


def needs_expectation(weights: ArrayLike, probabilities: ArrayLike) -> NDArray[np.float64]:
    """``sum_i W_i P(W_i | ...)`` over the last axis (the paper's needs equations).

    ``probabilities`` must lie in [0, 1] and ``weights`` be finite.
    """
    w = np.asarray(weights, dtype=np.float64)
    p = np.asarray(probabilities, dtype=np.float64)
    if not np.all(np.isfinite(w)):
        raise ValueError("needs_expectation: weights must be finite")
    if np.any((p < 0) | (p > 1)) or not np.all(np.isfinite(p)):
        raise ValueError("needs_expectation: probabilities must be in [0, 1]")
    return np.asarray(np.sum(w * p, axis=-1), dtype=np.float64)


def safety_expectation(hp: ArrayLike, config: NeedsConfig) -> NDArray[np.float64]:
    """Safety needs expectation ``N_s = hp / hp_max`` (clipped to [0, 1]).

    The one-behaviour case of :func:`needs_expectation` (weight 1, probability the
    fraction of HP left), computed directly.
    """
    return np.clip(np.asarray(hp, dtype=np.float64) / config.hp_max, 0.0, 1.0)


def basic_expectation(hp: ArrayLike, energy: ArrayLike, config: NeedsConfig) -> NDArray[np.float64]:
    """Basic needs expectation ``N_b = energy / energy_max``, 0 where safety is unmet."""
    nb = np.clip(np.asarray(energy, dtype=np.float64) / config.energy_max, 0.0, 1.0)
    safe = safety_expectation(hp, config) >= config.safety_threshold
    return np.asarray(np.where(safe, nb, 0.0), dtype=np.float64)


def needs_levels(hp: ArrayLike, energy: ArrayLike, config: NeedsConfig) -> NDArray[np.intp]:
    """Per agent: ``SAFETY_UNMET``, ``BASIC_UNMET`` or ``MET`` (the gating rule).

    Equal to comparing :func:`safety_expectation` and :func:`basic_expectation` with their
    thresholds (the clipping to [0, 1] cannot change a comparison with a threshold in
    [0, 1]), computed with two comparisons.
    """
    safe = np.asarray(hp, dtype=np.float64) >= config.safety_threshold * config.hp_max
    basic = np.asarray(energy, dtype=np.float64) >= config.basic_threshold * config.energy_max
    level = np.where(safe, np.where(basic, MET, BASIC_UNMET), SAFETY_UNMET)
    return np.asarray(level, dtype=np.intp)


def gate_formation(tree_formation: str, level: int) -> str:
    """The formation an explorer takes: the gated one if a lower need is unmet."""
    return GATED_FORMATION.get(int(level), tree_formation)

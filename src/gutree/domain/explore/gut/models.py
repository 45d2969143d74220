"""The decision models of the Explore GUT: ``"paper"`` (default) and ``"authors-code"``.

``"paper"`` is the paper's reading (docs/explore-gut.md). ``"authors-code"`` reproduces,
from their description (docs/reference.md, "Known quirks of the authors' code"), how the
authors' code decided, which produced their recorded trials:

1. **Level 1 transposed and cut to integers.** The authors' matrix has the aliens'
   strategies (with the aliens' Attack/Defend modifiers) as rows and the explorers' as
   columns; its row player gets ``int(1000 W)`` (a constant-sum game, explorers
   ``int(1000 W)`` against aliens ``1000 - int(1000 W)``: the same equilibria as the
   zero-sum game of ``int(1000 W)``) and *its* equilibrium strategy is recorded as the
   explorers' choice, the column player's as the aliens'. gutree's level-1 unit under this
   model is therefore ``floor(1000 W)`` transposed: row ``i`` (the recorded explorers'
   strategy) applies modifier ``i`` to the aliens. Levels 2 and 3 descend in the branch
   of that pure pair, read with the same swapped labels (the recorded explorers' choice
   indexes ``f_modulation`` and names the formation).
2. **One candidate list.** The explorers' "nearest" and "lowest ability" lists are one
   list, sorted by distance and then (last) by energy: both rank by attack ability
   ``t = gamma * e`` (the energy order), ties by mean distance
   (:func:`~gutree.domain.explore.gut.features_kernel.merged_ranking`).
3. **Pure equilibria only** (:func:`decide_pure`): the descent follows a unit's pure
   saddle point; at the first mixed unit it stops, and that unit and every level below
   take their first strategies (row 0 and column 0: Attack / Nearest / One group, the
   aliens Attack / Nearest / Independent). The Explore GUT's units never mix (every unit's
   payoff is separable, so each has a pure saddle point; docs/explore-gut.md), so the rule
   is tested on a crafted tree.
4. **Level-3 sign** ``+H``: the explorers maximise H as written (docs/needs.md,
   "Sign"), whatever ``NeedsConfig.utility_sign`` says. The level-2 sign stays
   ``NeedsConfig.utility_sign``'s (the quirk list names only the level-3 sign).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

import numpy as np
import numpy.typing as npt

from gutree.errors import ConfigError
from gutree.tree.decision import Decision, LevelStep, make_step
from gutree.tree.rules import first_max
from gutree.tree.structure import child_index

if TYPE_CHECKING:
    from gutree.tree import GUT

DecisionModel = Literal["paper", "authors-code"]
#: The decision models, the default first.
DECISION_MODELS: tuple[str, ...] = ("paper", "authors-code")
#: The authors' scale of W before the cut to an integer (docs/reference.md, level 1).
W_SCALE = 1000.0
#: ``Decision.rule`` of a :func:`decide_pure` decision.
PURE_RULE = "pure"


def check_decision_model(value: object, field: str = "decision_model") -> str:
    """``value`` if it is a decision model, else a ``ConfigError`` (a ``ValueError``)
    naming ``field`` (``--decision-model`` at the command line)."""
    if not isinstance(value, str) or value not in DECISION_MODELS:
        raise ConfigError(f"{field}: must be one of {DECISION_MODELS}, got {value!r}")
    return value


def decide_pure(gut: GUT, states: object, batch_size: int) -> list[Decision]:
    """The authors' descent: follow pure equilibria only, stop at the first mixed unit.

    Every unit is solved (one ``solve_batch`` per level, as the MAP rule does). Per state,
    from the root: a pure unit gives its saddle pair ``(g, k)`` and the descent enters its
    child; at the first mixed unit the descent stops, and that unit and every level below
    take ``(0, 0)`` (their first strategies). The steps below a stop are still recorded
    (units of the ``(0, 0)`` branch) so that every decision has one step a level; the
    first step with ``is_pure`` false is where the descent stopped.
    """
    sols = gut.solve_all(states, batch_size)
    bidx = np.arange(batch_size)
    unit = np.zeros(batch_size, dtype=np.int64)
    stopped = np.zeros(batch_size, dtype=bool)
    prefix = np.ones(batch_size)
    steps: list[list[LevelStep]] = [[] for _ in range(batch_size)]
    for level, s in zip(gut.levels, sols, strict=True):
        x, y = s.row_strategies[bidx, unit], s.col_strategies[bidx, unit]
        stopped |= ~s.is_pure[bidx, unit]
        g = np.where(stopped, 0, first_max(x)[0]).astype(np.int64)
        k = np.where(stopped, 0, first_max(y)[0]).astype(np.int64)
        probs = s.probs[bidx, unit]
        prefix = prefix * probs[bidx, g, k]
        for b in range(batch_size):
            u, gb, kb = int(unit[b]), int(g[b]), int(k[b])
            value, pure = float(s.values[b, u]), bool(s.is_pure[b, u])
            step = make_step(
                level, u, s.payoffs[b, u], x[b], y[b], value, pure, probs[b], gb, kb, None
            )
            steps[b].append(step)
        unit = child_index(level, unit, g, k)
    return [Decision(PURE_RULE, tuple(steps[b]), float(prefix[b])) for b in range(batch_size)]


def pure_paths(gut: GUT, states: object, batch_size: int) -> npt.NDArray[np.int64]:
    """The chosen ``(row, col)`` per state and level, ``(B, L, 2)``, of
    :func:`decide_pure` (the same descent) without building the decisions."""
    sols = gut.solve_all(states, batch_size)
    bidx = np.arange(batch_size)
    unit = np.zeros(batch_size, dtype=np.int64)
    stopped = np.zeros(batch_size, dtype=bool)
    out = np.zeros((batch_size, len(gut.levels), 2), dtype=np.int64)
    for i, (level, s) in enumerate(zip(gut.levels, sols, strict=True)):
        x, y = s.row_strategies[bidx, unit], s.col_strategies[bidx, unit]
        stopped |= ~s.is_pure[bidx, unit]
        g = np.where(stopped, 0, first_max(x)[0]).astype(np.int64)
        k = np.where(stopped, 0, first_max(y)[0]).astype(np.int64)
        out[:, i, 0], out[:, i, 1] = g, k
        unit = child_index(level, unit, g, k)
    return out


def stopped_level(decision: Decision) -> int | None:
    """The 0-based level at which a pure descent stopped (its first mixed unit), or None."""
    for i, step in enumerate(decision.steps):
        if not step.is_pure:
            return i
    return None

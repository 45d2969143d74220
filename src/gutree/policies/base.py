"""Shared parts of the explorer policies: the information model, the needs config and
the GUT decision rule, and the per-trial reset."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from gutree.domain.explore.contract import DecisionKnowledge
from gutree.domain.explore.gut.models import check_decision_model
from gutree.domain.explore.gut.summary import BatchedSummary
from gutree.needs.config import NeedsConfig
from gutree.policies.communication import Lists
from gutree.policies.info import CompleteInfo, InfoModel
from gutree.policies.knowledge import decision_knowledge

if TYPE_CHECKING:
    from gutree.domain.explore.config import ExploreConfig

#: What a GUT policy's last decision decided on: the stacked summaries, the deciders'
#: member lists, the aliens' ids and the deciding explorers (None: a team).
Knowledge = tuple[BatchedSummary, Lists, np.ndarray, np.ndarray | None]

#: Decision rules of :meth:`gutree.tree.GUT.decide`.
TREE_RULES = ("map", "greedy", "sample")


@dataclass
class PolicyBase:
    """``info`` (information model), ``needs_config`` (W/E/H, gating), ``rule`` and
    ``decision_model`` (``"paper"`` or ``"authors-code"``: how the GUT policies read the
    tree, docs/policies.md "Decision models")."""

    info: InfoModel = field(default_factory=CompleteInfo)
    needs_config: NeedsConfig = field(default_factory=NeedsConfig)
    rule: str = "map"
    decision_model: str = "paper"

    def __post_init__(self) -> None:
        if self.rule not in TREE_RULES:
            raise ValueError(
                f"{type(self).__name__}.rule: must be one of {TREE_RULES}, got {self.rule!r}"
            )
        check_decision_model(self.decision_model, f"{type(self).__name__}.decision_model")
        if not isinstance(self.info, InfoModel):
            raise ValueError(
                f"{type(self).__name__}.info: must be an InfoModel, got {type(self.info).__name__}"
            )
        self._knowledge: Knowledge | None = None

    @property
    def needs_watch(self) -> tuple[float, float]:
        """The HP and energy below which a need is unmet (the simulator decides again the
        tick an explorer falls below one: contract, ``needs_watch``)."""
        c = self.needs_config
        return c.safety_threshold * c.hp_max, c.basic_threshold * c.energy_max

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Reset the information model for a new trial."""
        self.info.reset(config, rng)
        self._knowledge = None

    def _knew(self, knowledge: Knowledge | None) -> None:
        """Keep what the current decision decides on (None: nobody decides on a summary);
        :meth:`last_knowledge` unpacks it only when asked (a traced trial)."""
        self._knowledge = knowledge

    def last_knowledge(self) -> DecisionKnowledge | None:
        """What the deciders of the last :meth:`decide` knew (contract: optional method),
        or None when nobody decided on a knowledge summary."""
        if self._knowledge is None:
            return None
        return decision_knowledge(*self._knowledge)

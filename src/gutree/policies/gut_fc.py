"""GUT (FC), ``gut-fc``: full cooperation (collective rationality), full communication
(paper, Interaction Experiments 4; appendix "Relative Definitions").

The communication graph is complete (paper: "a completely connected graph"), so one
exchange round brings information equilibrium: every living explorer pays one round per
decision (``comm_rounds = 1``), also when no alien is known (the round is how they learn
it). All decide with one GUT on the shared knowledge (all living explorers, every alien
any of them perceives; level 1 is the team's group utility over its members, see
``gutree.needs.winning.level1_matrix``) and act as one team: one formation, the chosen
number g of groups, group i engaging the i-th target of the level-2 rule's ranking
(cycling if fewer aliens), members split by
:func:`~gutree.domain.explore.groups.assign_groups` (balanced sizes; each group takes
the unassigned explorers nearest its target). No alien: Patrol, one group.

Extension (``graph="range"``): the communication graph is the range-limited one of the
view (``communication_range``); each connected component floods for its hop diameter D
(information equilibrium within the component), each member paying D rounds, and decides
as one team; components are batched in one tree call.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.domain.explore.gut.levels import decide_batch
from gutree.policies.base import PolicyBase
from gutree.policies.communication import (
    complete_flooding,
    flooding_lists,
    graph_lists,
    member_lists,
)
from gutree.policies.knowledge import batched_summary, local_aliens
from gutree.policies.orders import OrderBuilder, choice_targets, formation_codes

GRAPHS = ("complete", "range")


@dataclass
class GutFC(PolicyBase):
    """GUT (FC): one team, one GUT (module docstring)."""

    graph: str = "complete"

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.graph not in GRAPHS:
            raise ValueError(f"GutFC.graph: must be one of {GRAPHS}, got {self.graph!r}")

    @property
    def name(self) -> str:
        """``"gut-fc"``."""
        return "gut-fc"

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Orders for every explorer (one tree call for all teams)."""
        self._knew(None)
        self.info.observe(view)
        out = OrderBuilder(view)
        alive = np.asarray(view.alive, dtype=bool)
        if not alive.any():
            return out.build(self.needs_config)
        if self.graph == "complete":
            labels, rounds = complete_flooding(alive)
        else:
            labels, rounds = flooding_lists(graph_lists(view.communication_graph, alive), alive)
        out.comm[:] = rounds  # the complete graph: 1 round for every living explorer
        if self.graph == "complete":
            out.comm[alive] = 1
        teams = member_lists(labels, np.arange(int(labels.max()) + 1))
        known = local_aliens(view, teams)
        engaged = np.flatnonzero(known.any(axis=1))
        if engaged.size == 0:
            return out.build(self.needs_config)
        members = teams.take(engaged)
        batch, ids = batched_summary(view, members, known[engaged], self.info, rng)
        self._knew((batch, members, ids, None))
        choices = decide_batch(batch, self.needs_config, self.rule, rng, self.decision_model)
        codes = np.repeat(formation_codes(choices), members.sizes)
        out.engage_rows(members, codes, choice_targets(choices, ids))
        return out.build(self.needs_config)

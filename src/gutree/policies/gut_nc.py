"""GUT (NC), ``gut-nc``: noncooperation, no communication (paper, Interaction
Experiments 1; appendix "Relative Definitions").

Each living explorer that perceives an alien decides on its own knowledge summary: itself,
the explorers within its sensing range (its observation-graph neighbours: it perceives
them, it does not talk to them) and the aliens *it* perceives. Under incomplete
information its regressor reads only its own HP_uc (the hits it received: the hits its
neighbours received would have to be told), and HP_asc, the paper's average *system*
cost, as every policy does. All these trees are solved in one batched
:func:`~gutree.domain.explore.gut.decide_explore` call. Each explorer
takes its own decision's formation and its own role in it: with one group it engages the
first-ranked target of its level-2 rule; with g groups it splits the explorers it knows
by :func:`~gutree.domain.explore.groups.assign_groups` and engages its own group's
target. Nothing is agreed, so neighbours may engage different aliens. No communication
round is spent. Explorers that perceive no alien Patrol (Algorithm 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.domain.explore.gut.levels import decide_batch
from gutree.policies.communication import closed_lists
from gutree.policies.knowledge import batched_summary, own_rows
from gutree.policies.orders import OrderBuilder, choice_targets, formation_codes, row_groups
from gutree.policies.readings import EVENTS, NC_READINGS, member_rows, parts
from gutree.policies.timing import ReadingPolicy


@dataclass
class GutNC(ReadingPolicy):
    """GUT (NC): one GUT per explorer on its own perception (module docstring); its
    knowledge reading is the world's (``ExploreConfig.nc_reading``, set at ``reset``)."""

    READS = ("nc_reading", "nc_events")
    FIRST = (NC_READINGS[0], EVENTS[0])

    @property
    def name(self) -> str:
        """``"gut-nc"``."""
        return "gut-nc"

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Orders for every explorer (one batched tree call for all deciders)."""
        self._knew(None)
        self.info.observe(view)
        out = OrderBuilder(view)
        alive = np.asarray(view.alive, dtype=bool)
        n_part = parts(self.reading)[0]
        local = closed_lists(view.observation_graph, alive)
        known, decided, deciders = self.who_decides(view, local, out)
        if deciders.size == 0:
            return out.build(self.needs_config, decided)
        members = member_rows(local, n_part, deciders, view.n_explorers)
        own = own_rows(deciders, view.n_explorers)  # HP_uc: its own hits (it talks to nobody)
        batch, ids = batched_summary(view, members, known[deciders], self.info, rng, own)
        self._knew((batch, members, ids, deciders))
        choices = decide_batch(batch, self.needs_config, self.rule, rng, self.decision_model)
        targets = choice_targets(choices, ids)
        row = np.repeat(np.arange(deciders.size), members.sizes)
        entry = np.flatnonzero(members.indices == deciders[row])  # each decider's own entry
        group = row_groups(view, members, targets)[entry]
        out.formation[deciders] = formation_codes(choices)
        out.group[deciders] = group
        out.target[deciders] = targets[np.arange(deciders.size), group]
        return out.build(self.needs_config, decided)

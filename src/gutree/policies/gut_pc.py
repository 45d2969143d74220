"""GUT (PC), ``gut-pc``: partial cooperation, partial communication (paper, Interaction
Experiments 3; appendix "Relative Definitions").

The same partial communication as ``qmix-greedy``: each living explorer's knowledge is
itself, the explorers it observes and the aliens any of them perceives. Each explorer
that knows an alien decides Attack/Defend and the number of groups with its own GUT on
that local knowledge (all trees in one batched call). The explorers of one connected
component of the observation graph then agree on targets: the component's known aliens
ranked by lowest HP (ties: lower index); the component uses the number of groups most of
its deciders chose (ties: fewer groups) and group i engages the i-th lowest-HP alien
(with one group: one lowest-HP target for the whole component). Each member keeps its
own GUT's formation; a member without an alien in its local knowledge takes its
component's majority formation (ties: Attack). Communication: agreement on a minimum
over a component needs as many flooding rounds as the component's hop diameter, so
every member of a component of diameter D pays D rounds (the first carries the local
exchange); an isolated explorer pays none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.domain.explore.gut.levels import decide_explore
from gutree.policies.base import PolicyBase
from gutree.policies.communication import closed_neighbourhood, flooding
from gutree.policies.knowledge import build_summaries, local_aliens
from gutree.policies.orders import FORMATION_CODE, OrderBuilder, majority


@dataclass
class GutPC(PolicyBase):
    """GUT (PC): local GUTs, component-wide lowest-HP targets (module docstring)."""

    @property
    def name(self) -> str:
        """``"gut-pc"``."""
        return "gut-pc"

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Orders for every explorer."""
        self.info.observe(view)
        out = OrderBuilder(view)
        alive = np.asarray(view.alive, dtype=bool)
        labels, rounds = flooding(view.observation, alive)
        out.comm[:] = rounds
        local = closed_neighbourhood(view.observation, alive)
        known = local_aliens(view, local)
        deciders = np.flatnonzero(alive & known.any(axis=1))
        if deciders.size == 0:
            return out.build(self.needs_config)
        summaries = build_summaries(
            view, local[deciders], known[deciders], self.info, rng, deciders
        )
        decisions = decide_explore(
            summaries, self.needs_config, self.rule, rng, self.decision_model
        )
        formation = np.zeros(view.n_explorers, dtype=np.int64)
        groups = np.zeros(view.n_explorers, dtype=np.int64)
        formation[deciders] = [FORMATION_CODE[d.formation] for d in decisions]
        groups[deciders] = [d.groups for d in decisions]
        hp = np.asarray(view.alien_hp, dtype=np.float64)
        for c in np.unique(labels[deciders]).tolist():
            comp = np.flatnonzero(labels == c)
            ds = deciders[labels[deciders] == c]
            aliens = np.flatnonzero(known[comp].any(axis=0))
            ranked = aliens[np.argsort(hp[aliens], kind="stable")]
            g = majority(groups[ds], 4)
            targets = ranked[np.arange(g) % ranked.size]
            form = formation[comp]
            form[form == 0] = majority(formation[ds], 3)
            out.engage(comp, form, targets)
        return out.build(self.needs_config)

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
exchange); a component in which nobody perceives an alien has nothing to agree on, and
its members pay only that first round (how each learns that no neighbour perceives one,
as under ``qmix-greedy``); an isolated explorer pays none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.domain.explore.gut.levels import decide_batch
from gutree.policies.communication import (
    agreement_rounds,
    closed_lists,
    flooding_lists,
    member_lists,
)
from gutree.policies.knowledge import batched_summary
from gutree.policies.orders import OrderBuilder, formation_codes
from gutree.policies.readings import known_aliens, member_rows, parts
from gutree.policies.timing import ReadingPolicy, deciding


@dataclass
class GutPC(ReadingPolicy):
    """GUT (PC): local GUTs, component-wide lowest-HP targets (module docstring); its
    knowledge reading is QMIX-greedy's, the world's ``ExploreConfig.local_reading``."""

    @property
    def name(self) -> str:
        """``"gut-pc"``."""
        return "gut-pc"

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Orders for every explorer."""
        self._knew(None)
        self.info.observe(view)
        out = OrderBuilder(view)
        alive = np.asarray(view.alive, dtype=bool)
        local = closed_lists(view.observation_graph, alive)  # self loops: the same searches
        labels, rounds = flooding_lists(local, alive)
        n_part, m_part = parts(self.reading)
        known = known_aliens(view, local, m_part)
        informed = alive & known.any(axis=1)
        out.comm[:] = agreement_rounds(labels, rounds, informed)
        decided = deciding(self.events, self.memory, view, known, self.needs_config)
        if decided is not None:  # a component agrees again when one of its members has an event
            decided = alive & np.isin(labels, labels[decided])
            out.keep(alive & ~decided)
            informed &= decided
        deciders = np.flatnonzero(informed)
        if deciders.size == 0:
            return out.build(self.needs_config, decided)
        members = member_rows(local, n_part, deciders, view.n_explorers)
        batch, ids = batched_summary(view, members, known[deciders], self.info, rng)
        self._knew((batch, members, ids, deciders))
        choices = decide_batch(batch, self.needs_config, self.rule, rng, self.decision_model)
        formation = np.zeros(view.n_explorers, dtype=np.int64)
        groups = np.zeros(view.n_explorers, dtype=np.int64)
        formation[deciders] = formation_codes(choices)
        groups[deciders] = choices.groups
        comps = member_lists(labels, np.unique(labels[deciders]))
        hp = np.asarray(view.alien_hp, dtype=np.float64)
        form, targets = agree(comps.indptr, comps.indices, known, hp, formation, groups)
        out.engage_rows(comps, form, targets)
        return out.build(self.needs_config, decided)


@compiled
def _majority(values, minlength):  # type: ignore[no-untyped-def]
    """Most common value (ties to the smallest): ``orders.majority`` compiled."""
    counts = np.zeros(max(minlength, values.max() + 1 if values.size else 0), dtype=np.int64)
    for v in values:
        counts[v] += 1
    return np.argmax(counts)


@compiled
def agree(indptr, indices, known, hp, formation, groups):  # type: ignore[no-untyped-def]
    """Per component (row of the lists): its known aliens ranked by HP (stable: ties to
    the lower index), the majority number of groups g of its deciders (``groups > 0``;
    ties: fewer), targets ``(C, 3)`` the first g of the ranking, cycling (-1 past g);
    and each member's formation (``formation``, 0 for a non-decider, replaced by the
    deciders' majority; ties: Attack)."""
    n_c, n_a = indptr.shape[0] - 1, known.shape[1]
    targets = np.full((n_c, 3), -1, dtype=np.int64)
    form = np.zeros(indices.shape[0], dtype=np.int64)
    for c in range(n_c):
        mem = indices[indptr[c] : indptr[c + 1]]
        seen = np.zeros(n_a, dtype=np.bool_)
        for i in mem:
            seen |= known[i]
        aliens = np.flatnonzero(seen)
        ranked = aliens[np.argsort(hp[aliens], kind="mergesort")]
        ds = mem[groups[mem] > 0]
        g = _majority(groups[ds], 4)
        for k in range(g):
            targets[c, k] = ranked[k % ranked.size]
        major = _majority(formation[ds], 3)
        for p in range(mem.size):
            f = formation[mem[p]]
            form[indptr[c] + p] = major if f == 0 else f
    return form, targets

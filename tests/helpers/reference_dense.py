"""The decision path as it was before adjacency lists and batched summaries: boolean
``(n, n)`` matrices, one :class:`KnowledgeSummary` and one :class:`ExploreDecision` a
decider. Kept here as the reference the rewritten functions must equal bit for bit
(tests/policies/test_equal_to_dense.py): the data structures are unchanged; a rule that
changes on purpose changes here too, written densely (2026-12-19: GUT (PC) pays one round
where a component has nothing to agree on; GUT (NC)'s estimates read its own HP_uc row)."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.codes import ATTACK, DEFEND
from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.domain.explore.gut.levels import decide_explore
from gutree.domain.explore.gut.summary import KnowledgeSummary
from gutree.policies.base import PolicyBase
from gutree.policies.communication import component_rounds
from gutree.policies.info import AlienEstimates, InfoModel
from gutree.policies.knowledge import ENERGY_FLOOR, summary_row
from gutree.policies.learned import team_hp_uc
from gutree.policies.orders import FORMATION_CODE, OrderBuilder, majority, member_groups
from gutree.policies.qmix_greedy import win_at_means

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]


def closed_neighbourhood(adjacency: BoolArray, alive: BoolArray) -> BoolArray:
    """``(n, n)`` bool: row i marks i itself and its living neighbours (i alive).

    Rows of dead agents are all False.
    """
    adj = np.asarray(adjacency, dtype=bool)
    live = np.asarray(alive, dtype=bool)
    out: BoolArray = (adj | np.eye(adj.shape[0], dtype=bool)) & live[:, None] & live[None, :]
    return out


def hop_reach(adjacency: BoolArray, alive: BoolArray) -> tuple[BoolArray, IntArray]:
    """Reachability and eccentricity over the living agents, by frontier expansion.

    Returns ``reach (n, n)`` (i reaches k, i itself included; rows of the dead are
    False) and ``ecc (n,)`` (hops to the farthest agent i reaches; 0 when isolated or
    dead). Boolean matrix products: cheap for the team sizes of the Explore domain.
    """
    live = np.asarray(alive, dtype=bool)
    adj = (np.asarray(adjacency, dtype=bool) & live[:, None] & live[None, :]).astype(np.int64)
    reach = np.diag(live)
    ecc = np.zeros(live.shape[0], dtype=np.int64)
    hops = 0
    while True:
        grown = reach | ((reach.astype(np.int64) @ adj) > 0)
        changed = (grown != reach).any(axis=1)
        if not changed.any():
            return reach, ecc
        hops += 1
        ecc[changed] = hops
        reach = grown


def components(adjacency: BoolArray, alive: BoolArray) -> IntArray:
    """Connected component label of each living agent (0, 1, ... in order of the lowest
    member index), -1 for dead agents."""
    reach, _ = hop_reach(adjacency, alive)
    return _labels(reach, np.asarray(alive, dtype=bool))


def _labels(reach: BoolArray, live: BoolArray) -> IntArray:
    labels = np.full(live.shape[0], -1, dtype=np.int64)
    if live.any():
        first = np.argmax(reach[live], axis=1)  # lowest member index of each component
        _, inverse = np.unique(first, return_inverse=True)
        labels[live] = inverse.reshape(-1)
    return labels


def component_diameters(adjacency: BoolArray, labels: IntArray) -> IntArray:
    """Hop diameter of each component (``labels`` from :func:`components`); 0 for a
    single agent. Returns an array indexed by component label."""
    lab = np.asarray(labels, dtype=np.int64)
    n_comp = int(lab.max()) + 1 if lab.size and lab.max() >= 0 else 0
    _, ecc = hop_reach(adjacency, lab >= 0)
    out = np.zeros(n_comp, dtype=np.int64)
    live = lab >= 0
    np.maximum.at(out, lab[live], ecc[live])
    return out


def flooding(adjacency: BoolArray, alive: BoolArray) -> tuple[IntArray, IntArray]:
    """Component labels (as :func:`components`) and, per agent, the rounds of flooding
    until its component reaches information equilibrium: the component's hop diameter
    (0 for an isolated or dead agent)."""
    live = np.asarray(alive, dtype=bool)
    reach, ecc = hop_reach(adjacency, live)
    labels = _labels(reach, live)
    return labels, component_rounds(labels, ecc, live)


def complete_graph(alive: BoolArray) -> BoolArray:
    """The complete communication graph over the living agents (no self loops)."""
    live = np.asarray(alive, dtype=bool)
    g: BoolArray = live[:, None] & live[None, :]
    np.fill_diagonal(g, False)
    return g


def local_aliens(view: ExplorerView, members: BoolArray) -> BoolArray:
    """``(B, n_a)``: aliens perceived by at least one member of each decider."""
    m = np.asarray(members, dtype=np.int64)
    seen = (m @ np.asarray(view.perceived, dtype=np.int64)) > 0
    out: BoolArray = seen & np.asarray(view.alien_alive, dtype=bool)[None, :]
    return out


def estimates_for(
    view: ExplorerView, members: BoolArray, info: InfoModel, rng: np.random.Generator
) -> AlienEstimates:
    """E_uc and E_el of every alien for each decider (HP_uc pooled over its members)."""
    hp_uc = team_hp_uc(np.asarray(view.hp_uc, dtype=np.float64), members)
    return info.estimate(view, hp_uc, rng)


def build_summaries(
    view: ExplorerView,
    members: BoolArray,
    aliens: BoolArray,
    info: InfoModel,
    rng: np.random.Generator,
    self_ids: npt.ArrayLike | None = None,
    pooled: BoolArray | None = None,
) -> list[KnowledgeSummary]:
    """One :class:`KnowledgeSummary` per row of ``members`` / ``aliens``; HP_uc pooled
    over the rows of ``pooled`` (default ``members``).

    The information model is called once for the whole batch (rows in order), so its
    noise is ``rng.standard_normal((2, B, n_a))`` for the B rows (``gutree.policies.info``).
    Every row must hold at least one member.
    """
    mem = np.asarray(members, dtype=bool)
    al = np.asarray(aliens, dtype=bool)
    if mem.shape[0] == 0:
        return []
    est = estimates_for(view, mem if pooled is None else np.asarray(pooled, bool), info, rng)
    cost = np.asarray(est.attack_cost, dtype=np.float64)
    energy = np.maximum(np.asarray(est.energy, dtype=np.float64), ENERGY_FLOOR)
    ids = None if self_ids is None else np.asarray(self_ids, dtype=np.int64)
    out = []
    for b in range(mem.shape[0]):
        ei = np.flatnonzero(mem[b])
        ai = np.flatnonzero(al[b])
        out.append(
            summary_row(view, ei, ai, energy[b], cost[b], None if ids is None else int(ids[b]))
        )
    return out


def decide_fc(self: Any, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
    """Orders for every explorer (one tree call for all teams)."""
    self.info.observe(view)
    out = OrderBuilder(view)
    alive = np.asarray(view.alive, dtype=bool)
    if not alive.any():
        return out.build(self.needs_config)
    adjacency = complete_graph(alive) if self.graph == "complete" else view.communication
    labels, rounds = flooding(adjacency, alive)
    out.comm[:] = rounds  # the complete graph: 1 round for every living explorer
    if self.graph == "complete":
        out.comm[alive] = 1
    teams = labels[None, :] == np.arange(int(labels.max()) + 1)[:, None]
    known = local_aliens(view, teams)
    engaged = np.flatnonzero(known.any(axis=1))
    if engaged.size == 0:
        return out.build(self.needs_config)
    summaries = build_summaries(view, teams[engaged], known[engaged], self.info, rng)
    decisions = decide_explore(summaries, self.needs_config, self.rule, rng, self.decision_model)
    for t, d in zip(engaged.tolist(), decisions, strict=True):
        targets = np.asarray(d.target_ids, dtype=np.int64)
        out.engage(np.flatnonzero(teams[t]), FORMATION_CODE[d.formation], targets)
    return out.build(self.needs_config)


def decide_nc(self: Any, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
    """Orders for every explorer (one batched tree call for all deciders)."""
    self.info.observe(view)
    out = OrderBuilder(view)
    alive = np.asarray(view.alive, dtype=bool)
    known = np.asarray(view.perceived, dtype=bool) & np.asarray(view.alien_alive)[None, :]
    deciders = np.flatnonzero(alive & known.any(axis=1))
    if deciders.size == 0:
        return out.build(self.needs_config)
    members = closed_neighbourhood(view.observation, alive)[deciders]
    own = np.zeros((deciders.size, view.n_explorers), dtype=bool)
    own[np.arange(deciders.size), deciders] = True  # HP_uc: the decider's own hits
    summaries = build_summaries(view, members, known[deciders], self.info, rng, deciders, own)
    decisions = decide_explore(summaries, self.needs_config, self.rule, rng, self.decision_model)
    for i, d in zip(deciders.tolist(), decisions, strict=True):
        targets = np.asarray(d.target_ids, dtype=np.int64)
        group = 0
        if targets.size > 1:
            mem = np.asarray(d.member_ids, dtype=np.int64)
            group = int(member_groups(view, mem, targets)[int(np.flatnonzero(mem == i)[0])])
        out.formation[i] = FORMATION_CODE[d.formation]
        out.group[i] = group
        out.target[i] = targets[group]
    return out.build(self.needs_config)


def decide_pc(self: Any, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
    """Orders for every explorer."""
    self.info.observe(view)
    out = OrderBuilder(view)
    alive = np.asarray(view.alive, dtype=bool)
    labels, rounds = flooding(view.observation, alive)
    local = closed_neighbourhood(view.observation, alive)
    known = local_aliens(view, local)
    deciders = np.flatnonzero(alive & known.any(axis=1))
    for i in np.flatnonzero(alive):  # a component nobody in which knows an alien: one round
        comp = labels == labels[i]
        out.comm[i] = rounds[i] if known[comp].any() else min(int(rounds[i]), 1)
    if deciders.size == 0:
        return out.build(self.needs_config)
    summaries = build_summaries(view, local[deciders], known[deciders], self.info, rng, deciders)
    decisions = decide_explore(summaries, self.needs_config, self.rule, rng, self.decision_model)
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


def decide_qmix(self: Any, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
    """Orders for every explorer."""
    self.info.observe(view)
    out = OrderBuilder(view)
    alive = np.asarray(view.alive, dtype=bool)
    local = closed_neighbourhood(view.observation, alive)
    out.comm[:] = (local.sum(axis=1) > 1).astype(np.int64)
    known = local_aliens(view, local)
    deciders = np.flatnonzero(alive & known.any(axis=1))
    if deciders.size == 0:
        return out.build(self.needs_config)
    mem, kn = local[deciders], known[deciders]
    w = local_win_probability_dense(view, mem, kn, self, rng)
    out.formation[deciders] = np.where(w >= self.attack_threshold, ATTACK, DEFEND)
    hp = np.where(kn, np.asarray(view.alien_hp)[None, :], np.inf)
    out.target[deciders] = np.argmin(hp, axis=1)
    return out.build(self.needs_config)


def local_win_probability_dense(
    view: ExplorerView,
    members: BoolArray,
    known: BoolArray,
    policy: PolicyBase,
    rng: np.random.Generator,
) -> FloatArray:
    """W per decider from (n, m) at the mean energies of its members and known aliens."""
    cfg = policy.needs_config
    mf = members.astype(np.float64)
    n = mf.sum(axis=1)
    e_exp = (mf @ np.asarray(view.energy, dtype=np.float64)) / n
    est = estimates_for(view, members, policy.info, rng)
    return win_at_means(cfg, e_exp, n, known, est)

"""QMIX (PC), ``qmix-greedy``: the paper's baseline, its decision part only (paper,
Interaction Experiments 2). Not a learned QMIX: the paper itself uses only QMIX's
decentralised greedy execution, which it describes as a rule, implemented here.

Partial communication: each living explorer shares information with the explorers it
observes (observation-graph neighbours; one round each, for explorers with at least one
neighbour). On that local knowledge it computes the winning probability W of the paper's
level-1 formula (:func:`gutree.needs.winning.winning_probability`) from the numbers n of
known explorers (itself included) and m of known aliens, at their mean energies (aliens'
energies from the information model), abilities unmodulated; it attacks if
``W >= attack_threshold`` (default 0.5: winning at least as likely as not) and defends
otherwise, and targets the known alien with the lowest HP (ties: lower index), chosen on
its own (no agreement step). One group. No alien known: Patrol. Fully vectorised.

``decision_model`` (of :class:`~gutree.policies.base.PolicyBase`) has no effect here: the
authors' quirks are those of the GUT's descent (a transposed level-1 matrix, one candidate
list, pure equilibria, the level-3 sign), and this rule solves no matrix game: it compares
one unmodulated W with a threshold, and ``int(1000 W) >= 500`` exactly when ``W >= 0.5``
(docs/policies.md, "Decision models").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.codes import ATTACK, DEFEND
from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.needs.config import NeedsConfig
from gutree.needs.winning import winning_probability
from gutree.policies.base import PolicyBase
from gutree.policies.communication import Lists, closed_lists
from gutree.policies.info import AlienEstimates
from gutree.policies.knowledge import ENERGY_FLOOR, estimates_for, member_sums
from gutree.policies.orders import OrderBuilder
from gutree.policies.readings import member_rows, parts
from gutree.policies.timing import ReadingPolicy

BoolArray = npt.NDArray[np.bool_]
FloatArray = npt.NDArray[np.float64]
#: Default W threshold for Attack (docs/policies.md).
ATTACK_THRESHOLD = 0.5


@dataclass
class QmixGreedy(ReadingPolicy):
    """The paper's QMIX baseline as a greedy rule (module docstring)."""

    attack_threshold: float = ATTACK_THRESHOLD
    #: the world's knowledge reading (``ExploreConfig.local_reading``, set at ``reset``)

    def __post_init__(self) -> None:
        super().__post_init__()
        if not (np.isfinite(self.attack_threshold) and self.attack_threshold >= 0):
            raise ValueError(
                f"QmixGreedy.attack_threshold: must be >= 0, got {self.attack_threshold!r}"
            )

    @property
    def name(self) -> str:
        """``"qmix-greedy"``."""
        return "qmix-greedy"

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Orders for every explorer."""
        self.info.observe(view)
        out = OrderBuilder(view)
        alive = np.asarray(view.alive, dtype=bool)
        local = closed_lists(view.observation_graph, alive)
        out.comm[:] = (local.sizes > 1).astype(np.int64)
        n_part = parts(self.reading)[0]
        known, decided, deciders = self.who_decides(view, local, out)
        if deciders.size == 0:
            return out.build(self.needs_config, decided)
        mem, kn = member_rows(local, n_part, deciders, view.n_explorers), known[deciders]
        w = local_win_probability(view, mem, kn, self, rng)
        out.formation[deciders] = np.where(w >= self.attack_threshold, ATTACK, DEFEND)
        hp = np.where(kn, np.asarray(view.alien_hp)[None, :], np.inf)
        out.target[deciders] = np.argmin(hp, axis=1)
        return out.build(self.needs_config, decided)


def local_win_probability(
    view: ExplorerView,
    members: Lists | BoolArray,
    known: BoolArray,
    policy: PolicyBase,
    rng: np.random.Generator,
) -> FloatArray:
    """W per decider from (n, m) at the mean energies of its members (lists, or a
    boolean ``(B, n_e)`` mask) and known aliens."""
    cfg = policy.needs_config
    lists = members if isinstance(members, Lists) else Lists.from_dense(members)
    n = lists.sizes.astype(np.float64)
    e_exp = member_sums(np.asarray(view.energy, dtype=np.float64), lists) / n
    est = estimates_for(view, lists, policy.info, rng)
    return win_at_means(cfg, e_exp, n, known, est)


def win_at_means(
    cfg: NeedsConfig, e_exp: FloatArray, n: FloatArray, known: BoolArray, est: AlienEstimates
) -> FloatArray:
    """W per decider from its ``n`` members' mean energy ``e_exp`` and its known aliens
    (``known (B, n_a)``) at their mean estimated energy (floored)."""
    kf = known.astype(np.float64)
    m = kf.sum(axis=1)
    e_al = np.maximum((np.asarray(est.energy) * kf).sum(axis=1) / m, ENERGY_FLOOR)
    return winning_probability(
        cfg.explorer_gamma * e_exp,
        cfg.explorer_delta * e_exp,
        cfg.alien_gamma * e_al,
        cfg.alien_delta * e_al,
        n,
        m,
        cfg,
    )

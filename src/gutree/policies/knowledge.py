"""Knowledge summaries built from an :class:`ExplorerView` for a set of deciders.

A *decider* is one explorer (GUT (NC)), one explorer with the explorers it observes
(partial communication) or a whole connected group (GUT (FC)). It is given as a row of
two boolean masks: ``members (B, n_e)``, the explorers whose state it knows, and
``aliens (B, n_a)``, the aliens it knows. The information model fills in each known
alien's unit attack cost (E_uc) and energy level (E_el); positions and HP of perceived
aliens are observed directly (the paper estimates only E_uc and E_el). Ids in the
summaries are the view's indices (explorer i has id i, alien j has id j).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.contract import ExplorerView
from gutree.domain.explore.gut.summary import AgentTable, KnowledgeSummary
from gutree.policies.info import AlienEstimates, InfoModel
from gutree.policies.learned import team_hp_uc

BoolArray = npt.NDArray[np.bool_]
FloatArray = npt.NDArray[np.float64]
#: Lower bound of a known alien's energy in a summary: W divides by the aliens' mean
#: abilities (t = gamma * e), which must stay > 0 when every known alien is exhausted.
ENERGY_FLOOR = 1e-6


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
) -> list[KnowledgeSummary]:
    """One :class:`KnowledgeSummary` per row of ``members`` / ``aliens``.

    The information model is called once for the whole batch (rows in order), so its
    noise is ``rng.standard_normal((2, B, n_a))`` for the B rows (``gutree.policies.info``).
    Every row must hold at least one member.
    """
    mem = np.asarray(members, dtype=bool)
    al = np.asarray(aliens, dtype=bool)
    if mem.shape[0] == 0:
        return []
    est = estimates_for(view, mem, info, rng)
    cost = np.asarray(est.attack_cost, dtype=np.float64)
    energy = np.maximum(np.asarray(est.energy, dtype=np.float64), ENERGY_FLOOR)
    ids = None if self_ids is None else np.asarray(self_ids, dtype=np.int64)
    out = []
    for b in range(mem.shape[0]):
        ei = np.flatnonzero(mem[b])
        ai = np.flatnonzero(al[b])
        explorers = AgentTable(
            ei.astype(np.int64),
            np.asarray(view.positions[ei], dtype=np.float64),
            np.asarray(view.hp[ei], dtype=np.float64),
            np.asarray(view.energy[ei], dtype=np.float64),
            np.asarray(view.unit_attack_cost[ei], dtype=np.float64),
        )
        known = AgentTable(
            ai.astype(np.int64),
            np.asarray(view.alien_positions[ai], dtype=np.float64).reshape(-1, 2),
            np.asarray(view.alien_hp[ai], dtype=np.float64),
            energy[b, ai],
            cost[b, ai],
        )
        out.append(KnowledgeSummary(explorers, known, None if ids is None else int(ids[b])))
    return out

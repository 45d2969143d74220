"""Knowledge summaries built from an :class:`ExplorerView` for a set of deciders.

A *decider* is one explorer (GUT (NC)), one explorer with the explorers it observes
(partial communication) or a whole connected group (GUT (FC)). It is given as a row of
``members`` (:class:`~gutree.policies.communication.Lists`: the explorers whose state it
knows) and a row of ``aliens (B, n_a)`` (bool: the aliens it knows). The information
model fills in each known alien's unit attack cost (E_uc) and energy level (E_el);
positions and HP of perceived aliens are observed directly (the paper estimates only E_uc
and E_el). Ids in the summaries are the view's indices (explorer i has id i, alien j has
id j).

No ``(B, n_e)`` member matrix is held whole: the sums over members that the old matrix
products computed are computed by the same products over blocks of at most
:data:`BLOCK` rows (each block a matrix of two rows or more, as the whole was, unless
the batch has one row), which gives every row the same value.
"""

from __future__ import annotations

import itertools

import numpy as np
import numpy.typing as npt

from gutree._jit import compiled
from gutree.domain.explore.contract import DecisionKnowledge, ExplorerView
from gutree.domain.explore.gut.summary import (
    AgentTable,
    BatchedSide,
    BatchedSummary,
    KnowledgeSummary,
)
from gutree.policies.communication import Lists
from gutree.policies.info import AlienEstimates, CompleteInfo, InfoModel
from gutree.policies.learned import team_hp_uc

BoolArray = npt.NDArray[np.bool_]
FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
#: Lower bound of a known alien's energy in a summary: W divides by the aliens' mean
#: abilities (t = gamma * e), which must stay > 0 when every known alien is exhausted.
ENERGY_FLOOR = 1e-6
#: Rows of a member block (memory ``BLOCK x n_e`` at most, see the module docstring).
BLOCK = 256


def blocks(n_rows: int) -> list[tuple[int, int]]:
    """``(lo, hi)`` row blocks of at most ``BLOCK + 1`` rows covering ``n_rows``; no block
    has one row unless ``n_rows`` is 1 (a one-row product is a different BLAS call)."""
    edges = [*range(0, n_rows, BLOCK), n_rows]
    if len(edges) > 2 and edges[-1] - edges[-2] == 1:
        del edges[-2]
    return list(itertools.pairwise(edges))


def _as_lists(members: Lists | npt.ArrayLike) -> Lists:
    return members if isinstance(members, Lists) else Lists.from_dense(members)


@compiled
def _local_aliens(indptr, indices, perceived, alien_alive):  # type: ignore[no-untyped-def]
    b_rows, n_a = indptr.shape[0] - 1, perceived.shape[1]
    out = np.zeros((b_rows, n_a), dtype=np.bool_)
    for b in range(b_rows):
        for p in range(indptr[b], indptr[b + 1]):
            i = indices[p]
            for j in range(n_a):
                if perceived[i, j] and alien_alive[j]:
                    out[b, j] = True
    return out


def local_aliens(view: ExplorerView, members: Lists | npt.ArrayLike) -> BoolArray:
    """``(B, n_a)``: living aliens perceived by at least one member of each decider."""
    lists = _as_lists(members)
    out: BoolArray = _local_aliens(
        lists.indptr,
        lists.indices,
        np.asarray(view.perceived, dtype=np.bool_),
        np.asarray(view.alien_alive, dtype=np.bool_),
    )
    return out


def member_sums(values: FloatArray, members: Lists) -> FloatArray:
    """``members_dense @ values`` (rows of 0/1 floats times ``values (n_e, ...)``), by
    blocks of rows (module docstring)."""
    vals = np.asarray(values, dtype=np.float64)
    out = np.empty((members.n_rows, *vals.shape[1:]))
    for lo, hi in blocks(members.n_rows):
        out[lo:hi] = members.dense(lo, hi).astype(np.float64) @ vals
    return out


def pooled_hp_uc(view: ExplorerView, members: Lists) -> FloatArray:
    """:func:`~gutree.policies.learned.team_hp_uc` of each decider, by blocks of rows."""
    hp_uc = np.asarray(view.hp_uc, dtype=np.float64)
    out = np.empty((members.n_rows, hp_uc.shape[1]))
    for lo, hi in blocks(members.n_rows):
        out[lo:hi] = team_hp_uc(hp_uc, members.dense(lo, hi))
    return out


def own_rows(deciders: npt.ArrayLike, n_explorers: int) -> Lists:
    """One row per decider holding only itself: whose HP_uc a decider that does not
    communicate knows (its own: the hits it received)."""
    ids = np.asarray(deciders, dtype=np.int64)
    return Lists(np.arange(ids.size + 1, dtype=np.int64), ids.copy(), int(n_explorers))


def estimates_for(
    view: ExplorerView, members: Lists | npt.ArrayLike, info: InfoModel, rng: np.random.Generator
) -> AlienEstimates:
    """E_uc and E_el of every alien for each decider (HP_uc pooled over its members;
    :class:`CompleteInfo` does not read HP_uc, so it is not pooled for it)."""
    lists = _as_lists(members)
    if type(info) is CompleteInfo:
        hp_uc: FloatArray = np.broadcast_to(np.zeros(()), (lists.n_rows, view.n_aliens))
    else:
        hp_uc = pooled_hp_uc(view, lists)
    return info.estimate(view, hp_uc, rng)


@compiled
def _gather(indptr, indices, cols, known, cost, energy, floor, a_cols):  # type: ignore[no-untyped-def]
    """Left-aligned explorer ``(B, K)`` and alien ``(B, M)`` columns (xy ``(., ., 2)``,
    hp, energy, cost), their masks and the aliens' ids (-1 padding), each its own
    C-contiguous array (slices of one packed array were contiguous or not depending on
    whether B, K or M was 1, so the features kernel was compiled for four layouts)."""
    b_rows, n_a = known.shape
    k_max, m_max = 1, 1
    for b in range(b_rows):
        k_max = max(k_max, indptr[b + 1] - indptr[b])
        m_max = max(m_max, known[b].sum())
    e_xy, a_xy = np.zeros((b_rows, k_max, 2)), np.zeros((b_rows, m_max, 2))
    e_col, a_col = np.zeros((3, b_rows, k_max)), np.zeros((3, b_rows, m_max))
    emask = np.zeros((b_rows, k_max), dtype=np.bool_)
    amask = np.zeros((b_rows, m_max), dtype=np.bool_)
    ids = np.full((b_rows, m_max), -1, dtype=np.int64)
    for b in range(b_rows):
        for p in range(indptr[b], indptr[b + 1]):
            s, k = p - indptr[b], indices[p]
            e_xy[b, s, 0], e_xy[b, s, 1] = cols[k, 0], cols[k, 1]
            for c in range(3):
                e_col[c, b, s] = cols[k, c + 2]
            emask[b, s] = True
        s = 0
        for j in range(n_a):
            if known[b, j]:
                a_xy[b, s, 0], a_xy[b, s, 1] = a_cols[j, 0], a_cols[j, 1]
                a_col[0, b, s] = a_cols[j, 2]
                a_col[1, b, s] = max(energy[b, j], floor)
                a_col[2, b, s] = cost[b, j]
                amask[b, s] = True
                ids[b, s] = j
                s += 1
    explorers = (e_xy, e_col[0], e_col[1], e_col[2], emask)
    return explorers, (a_xy, a_col[0], a_col[1], a_col[2], amask), ids


def batched_summary(
    view: ExplorerView,
    members: Lists,
    aliens: BoolArray,
    info: InfoModel,
    rng: np.random.Generator,
    pooled: Lists | None = None,
) -> tuple[BatchedSummary, IntArray]:
    """The deciders' summaries stacked (what :func:`build_summaries` then
    :func:`~gutree.domain.explore.gut.summary.stack` give, the same values), and the
    ids of each state's aliens ``(B, M)`` (-1 padding). One information-model call.

    ``pooled``: per decider, the explorers whose HP_uc it knows (default ``members``; a
    decider that does not communicate knows only its own hits, see :func:`own_rows`)."""
    est = estimates_for(view, members if pooled is None else pooled, info, rng)
    cols = np.column_stack(
        [np.asarray(view.positions, dtype=np.float64), view.hp, view.energy,
         view.unit_attack_cost]
    ).astype(np.float64)  # fmt: skip
    a_cols = np.column_stack(
        [np.asarray(view.alien_positions, dtype=np.float64).reshape(-1, 2), view.alien_hp]
    ).astype(np.float64)
    explorers, aliens_side, ids = _gather(
        members.indptr, members.indices, cols, np.asarray(aliens, dtype=np.bool_),
        np.asarray(est.attack_cost, dtype=np.float64), np.asarray(est.energy, dtype=np.float64),
        ENERGY_FLOOR, a_cols,
    )  # fmt: skip
    return BatchedSummary(BatchedSide(*explorers), BatchedSide(*aliens_side)), ids


def summary_row(
    view: ExplorerView,
    members: IntArray,
    aliens: IntArray,
    energy: FloatArray,
    cost: FloatArray,
    self_id: int | None,
) -> KnowledgeSummary:
    """The summary of one decider: its ``members`` (explorer indices) as the view has
    them, and its known ``aliens`` (indices) with the estimated ``energy`` and attack
    ``cost`` of every alien (rows of the information model's estimates)."""
    explorers = AgentTable(
        members.astype(np.int64),
        np.asarray(view.positions[members], dtype=np.float64),
        np.asarray(view.hp[members], dtype=np.float64),
        np.asarray(view.energy[members], dtype=np.float64),
        np.asarray(view.unit_attack_cost[members], dtype=np.float64),
    )
    known = AgentTable(
        aliens.astype(np.int64),
        np.asarray(view.alien_positions[aliens], dtype=np.float64).reshape(-1, 2),
        np.asarray(view.alien_hp[aliens], dtype=np.float64),
        energy[aliens],
        cost[aliens],
    )
    return KnowledgeSummary(explorers, known, self_id)


def build_summaries(
    view: ExplorerView,
    members: Lists | npt.ArrayLike,
    aliens: BoolArray,
    info: InfoModel,
    rng: np.random.Generator,
    self_ids: npt.ArrayLike | None = None,
) -> list[KnowledgeSummary]:
    """One :class:`KnowledgeSummary` per row of ``members`` (lists or a boolean mask) /
    ``aliens``.

    The information model is called once for the whole batch (rows in order), so its
    noise is ``rng.standard_normal((2, B, n_a))`` for the B rows (``gutree.policies.info``).
    Every row must hold at least one member.
    """
    lists = _as_lists(members)
    al = np.asarray(aliens, dtype=bool)
    if lists.n_rows == 0:
        return []
    est = estimates_for(view, lists, info, rng)
    cost = np.asarray(est.attack_cost, dtype=np.float64)
    energy = np.maximum(np.asarray(est.energy, dtype=np.float64), ENERGY_FLOOR)
    ids = None if self_ids is None else np.asarray(self_ids, dtype=np.int64)
    out = []
    for b in range(lists.n_rows):
        ei = lists.row(b)
        ai = np.flatnonzero(al[b])
        out.append(
            summary_row(view, ei, ai, energy[b], cost[b], None if ids is None else int(ids[b]))
        )
    return out


def _flat(side: BatchedSide) -> tuple[IntArray, FloatArray]:
    """``(B + 1,)`` row pointers and the ``(K, 5)`` present rows of a padded side."""
    ptr = np.zeros(side.mask.shape[0] + 1, dtype=np.int64)
    np.cumsum(side.mask.sum(axis=1), out=ptr[1:])
    cols = np.concatenate(
        [side.xy, side.hp[..., None], side.energy[..., None], side.attack_cost[..., None]], axis=2
    )
    return ptr, cols[side.mask]


def decision_knowledge(
    batch: BatchedSummary, members: Lists, alien_ids: IntArray, self_ids: IntArray | None
) -> DecisionKnowledge:
    """The deciders' summaries of :func:`batched_summary` as flat arrays (what a traced
    trial records with each decision): members' ids from ``members``, the aliens' from
    ``alien_ids`` (-1 padding), ``self_ids`` the deciding explorers (None: -1, a team)."""
    e_ptr, e_state = _flat(batch.explorers)
    a_ptr, a_state = _flat(batch.aliens)
    ids = np.asarray(alien_ids, dtype=np.int64)
    b = batch.batch_size
    own = np.full(b, -1, dtype=np.int64) if self_ids is None else np.asarray(self_ids, np.int64)
    return DecisionKnowledge(
        self_id=own.copy(),
        explorer_ptr=e_ptr,
        explorer_id=np.asarray(members.indices, dtype=np.int64).copy(),
        explorer_state=e_state,
        alien_ptr=a_ptr,
        alien_id=ids[batch.aliens.mask].copy(),
        alien_state=a_state,
    )

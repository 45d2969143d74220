"""Communication graphs of the explorers: neighbourhoods, components, diameters, rounds.

Paper, appendix "Relative Definitions": *partial communication* shares information only
with the agents in the sensing (observable) range, i.e. along the observation graph;
*full communication* uses a completely connected graph and exchanges data "until the
group reaches Information Equilibrium" (every member holds the same information). On a
graph of diameter ``D`` flooding reaches information equilibrium after ``D`` rounds; on
the complete graph ``D = 1``: one round.

Graphs are held as adjacency lists (:class:`Lists`, compressed rows: ``indptr``,
``indices``), never as an ``(n, n)`` matrix. :func:`graph_lists` is the one place that
reads a graph of the :class:`~gutree.domain.explore.contract.ExplorerView` (a boolean
matrix without self loops today); the searches run compiled over the lists: one
breadth-first search from every living agent, ``O(n (n + e))`` time and ``O(n + e)``
memory.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gutree._jit import compiled
from gutree.domain.explore.contract import Adjacency

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class Lists:
    """Rows of column indices (compressed rows): row b is
    ``indices[indptr[b]:indptr[b + 1]]``, ascending; ``n_cols`` columns in all."""

    indptr: IntArray
    indices: IntArray
    n_cols: int

    @property
    def n_rows(self) -> int:
        """Number of rows."""
        return int(self.indptr.shape[0]) - 1

    @property
    def sizes(self) -> IntArray:
        """``(n_rows,)`` entries a row."""
        out: IntArray = np.diff(self.indptr)
        return out

    def row(self, b: int) -> IntArray:
        """The indices of row ``b``."""
        return self.indices[self.indptr[b] : self.indptr[b + 1]]

    def take(self, rows: npt.ArrayLike) -> Lists:
        """The lists of ``rows`` (in that order)."""
        ptr, idx = _take_rows(self.indptr, self.indices, np.asarray(rows, dtype=np.int64))
        return Lists(ptr, idx, self.n_cols)

    def dense(self, lo: int, hi: int) -> BoolArray:
        """Rows ``lo:hi`` as a boolean ``(hi - lo, n_cols)`` block."""
        out: BoolArray = _dense_rows(self.indptr, self.indices, lo, hi, self.n_cols)
        return out

    @classmethod
    def from_dense(cls, mask: npt.ArrayLike) -> Lists:
        """The lists of the True entries of a boolean ``(B, n)`` mask."""
        m = np.asarray(mask, dtype=bool)
        rows, cols = np.nonzero(m)
        indptr = np.zeros(m.shape[0] + 1, dtype=np.int64)
        np.cumsum(np.bincount(rows, minlength=m.shape[0]), out=indptr[1:])
        return cls(indptr, cols.astype(np.int64), int(m.shape[1]))


@compiled
def _take_rows(indptr, indices, rows):  # type: ignore[no-untyped-def]
    ptr = np.zeros(rows.shape[0] + 1, dtype=np.int64)
    for b in range(rows.shape[0]):
        ptr[b + 1] = ptr[b] + indptr[rows[b] + 1] - indptr[rows[b]]
    out = np.empty(ptr[-1], dtype=np.int64)
    for b in range(rows.shape[0]):
        lo = indptr[rows[b]]
        for p in range(ptr[b + 1] - ptr[b]):
            out[ptr[b] + p] = indices[lo + p]
    return ptr, out


@compiled
def _dense_rows(indptr, indices, lo, hi, n_cols):  # type: ignore[no-untyped-def]
    out = np.zeros((hi - lo, n_cols), dtype=np.bool_)
    for b in range(lo, hi):
        for p in range(indptr[b], indptr[b + 1]):
            out[b - lo, indices[p]] = True
    return out


@compiled
def _living_lists(adjacency, alive, closed):  # type: ignore[no-untyped-def]
    """Row i: the living j != i with ``adjacency[i, j]`` (i alive; dead rows empty),
    with i itself in its place when ``closed``. One pass over the matrix."""
    n = alive.shape[0]
    ptr = np.zeros(n + 1, dtype=np.int64)
    for i in range(n):
        k = 0
        if alive[i]:
            for j in range(n):
                if alive[j] and ((closed and j == i) or (j != i and adjacency[i, j])):
                    k += 1
        ptr[i + 1] = ptr[i] + k
    out = np.empty(ptr[n], dtype=np.int64)
    for i in range(n):
        p = ptr[i]
        if alive[i]:
            for j in range(n):
                if alive[j] and ((closed and j == i) or (j != i and adjacency[i, j])):
                    out[p] = j
                    p += 1
    return ptr, out


@compiled
def _living_rows(indptr, indices, alive, closed):  # type: ignore[no-untyped-def]
    """:func:`_living_lists` from sparse rows (ascending): the same lists, without a
    matrix."""
    n = alive.shape[0]
    ptr = np.zeros(n + 1, dtype=np.int64)
    out = np.empty(indices.shape[0] + n, dtype=np.int64)
    p = 0
    for i in range(n):
        if alive[i]:
            placed = not closed
            for q in range(indptr[i], indptr[i + 1]):
                j = indices[q]
                if not placed and j > i:
                    out[p] = i
                    p += 1
                    placed = True
                if j != i and alive[j]:
                    out[p] = j
                    p += 1
            if not placed:
                out[p] = i
                p += 1
        ptr[i + 1] = p
    return ptr, out[:p].copy()


def graph_lists(
    adjacency: npt.ArrayLike | Adjacency, alive: npt.ArrayLike, closed: bool = False
) -> Lists:
    """Adjacency lists of a view's graph over the living agents (row i lists i's living
    neighbours, no self loop; empty when i is dead). With ``closed``, row i also holds i
    (its closed neighbourhood). ``adjacency`` is the view's sparse graph
    (:class:`~gutree.domain.explore.contract.Adjacency`, e.g. ``view.observation_graph``:
    no n x n array) or a boolean matrix. The view's graphs reach the policies only here."""
    live = np.asarray(alive, dtype=np.bool_)
    if isinstance(adjacency, Adjacency):
        ptr, idx = _living_rows(adjacency.indptr, adjacency.indices, live, closed)
    else:
        ptr, idx = _living_lists(np.asarray(adjacency, dtype=np.bool_), live, closed)
    return Lists(ptr, idx, int(live.shape[0]))


def closed_lists(adjacency: npt.ArrayLike | Adjacency, alive: npt.ArrayLike) -> Lists:
    """Row i: i itself and its living neighbours (i alive); rows of the dead are empty."""
    return graph_lists(adjacency, alive, closed=True)


@compiled
def _bfs_all(indptr, indices, alive):  # type: ignore[no-untyped-def]
    """From every living agent s, a breadth-first search along the lists: ``first[s]``
    the lowest index s reaches (s included), ``ecc[s]`` the hops to the farthest."""
    n = alive.shape[0]
    first = np.full(n, -1, dtype=np.int64)
    ecc = np.zeros(n, dtype=np.int64)
    dist = np.full(n, -1, dtype=np.int64)
    queue = np.empty(n, dtype=np.int64)
    for s in range(n):
        if not alive[s]:
            continue
        queue[0] = s
        dist[s] = 0
        head, tail, low, far = 0, 1, s, 0
        while head < tail:
            u = queue[head]
            head += 1
            for p in range(indptr[u], indptr[u + 1]):
                v = indices[p]
                if dist[v] < 0 and alive[v]:
                    dist[v] = dist[u] + 1
                    far = dist[v]
                    low = min(low, v)
                    queue[tail] = v
                    tail += 1
        first[s] = low
        ecc[s] = far
        for q in range(tail):
            dist[queue[q]] = -1
    return first, ecc


def hop_eccentricity(lists: Lists, alive: npt.ArrayLike) -> tuple[IntArray, IntArray]:
    """Per living agent, the lowest index it reaches (itself included) and its
    eccentricity (hops to the farthest agent it reaches); -1 and 0 for the dead."""
    first, ecc = _bfs_all(lists.indptr, lists.indices, np.asarray(alive, dtype=np.bool_))
    return first, ecc


def _labels(first: IntArray, live: BoolArray) -> IntArray:
    labels = np.full(live.shape[0], -1, dtype=np.int64)
    if live.any():
        _, inverse = np.unique(first[live], return_inverse=True)
        labels[live] = inverse.reshape(-1)
    return labels


def flooding_lists(lists: Lists, alive: npt.ArrayLike) -> tuple[IntArray, IntArray]:
    """:func:`flooding` on adjacency lists."""
    live = np.asarray(alive, dtype=bool)
    first, ecc = hop_eccentricity(lists, live)
    labels = _labels(first, live)
    return labels, component_rounds(labels, ecc, live)


def component_rounds(labels: IntArray, ecc: IntArray, live: BoolArray) -> IntArray:
    """Per agent, its component's hop diameter (the largest eccentricity ``ecc`` among
    the living agents of its label); 0 for the dead."""
    rounds = np.zeros(live.shape[0], dtype=np.int64)
    if live.any():
        diam = np.zeros(int(labels.max()) + 1, dtype=np.int64)
        np.maximum.at(diam, labels[live], ecc[live])
        rounds[live] = diam[labels[live]]
    return rounds


def agreement_rounds(labels: IntArray, rounds: IntArray, informed: BoolArray) -> IntArray:
    """Rounds paid when a component floods only if it has something to agree on: an agent
    of a component with an ``informed`` living member (one that knows an alien) pays its
    ``rounds`` (the hop diameter, :func:`component_rounds`); the members of a component
    where nobody is informed pay the one local exchange that tells them so
    (``min(rounds, 1)``: an isolated agent pays none). ``labels`` -1 marks the dead, who
    pay none."""
    lab = np.asarray(labels, dtype=np.int64)
    out = np.asarray(rounds, dtype=np.int64).copy()
    live = lab >= 0
    out[~live] = 0
    if not live.any():
        return out
    engaged = np.zeros(int(lab.max()) + 1, dtype=bool)
    engaged[lab[live & np.asarray(informed, dtype=bool)]] = True
    idle = live & ~engaged[np.where(live, lab, 0)]
    out[idle] = np.minimum(out[idle], 1)
    return out


def flooding(adjacency: npt.ArrayLike, alive: npt.ArrayLike) -> tuple[IntArray, IntArray]:
    """Component labels (0, 1, ... in order of the lowest member index, -1 for the dead)
    and, per agent, the rounds of flooding until its component reaches information
    equilibrium: the component's hop diameter (0 for an isolated or dead agent)."""
    return flooding_lists(graph_lists(adjacency, alive), alive)


def components(adjacency: npt.ArrayLike, alive: npt.ArrayLike) -> IntArray:
    """Connected component label of each living agent (0, 1, ... in order of the lowest
    member index), -1 for dead agents."""
    return flooding(adjacency, alive)[0]


def component_diameters(adjacency: npt.ArrayLike, labels: IntArray) -> IntArray:
    """Hop diameter of each component (``labels`` from :func:`components`); 0 for a
    single agent. Returns an array indexed by component label."""
    lab = np.asarray(labels, dtype=np.int64)
    n_comp = int(lab.max()) + 1 if lab.size and lab.max() >= 0 else 0
    live = lab >= 0
    _, ecc = hop_eccentricity(graph_lists(adjacency, live), live)
    out = np.zeros(n_comp, dtype=np.int64)
    np.maximum.at(out, lab[live], ecc[live])
    return out


def complete_flooding(alive: npt.ArrayLike) -> tuple[IntArray, IntArray]:
    """:func:`flooding` on the complete graph over the living agents, without the graph:
    one component (label 0) of diameter 1 (0 when only one agent lives)."""
    live = np.asarray(alive, dtype=bool)
    labels = np.where(live, 0, -1).astype(np.int64)
    rounds = np.zeros(live.shape[0], dtype=np.int64)
    rounds[live] = 1 if int(live.sum()) > 1 else 0
    return labels, rounds


def member_lists(labels: IntArray, which: npt.ArrayLike) -> Lists:
    """Row c: the agents whose label is ``which[c]`` (ascending)."""
    lab = np.asarray(labels, dtype=np.int64)
    want = np.asarray(which, dtype=np.int64)
    slot = np.full(int(lab.max()) + 1 if lab.size and lab.max() >= 0 else 0, -1, np.int64)
    slot[want] = np.arange(want.size)
    agents = np.flatnonzero(lab >= 0)
    rows = slot[lab[agents]]
    keep = rows >= 0
    agents, rows = agents[keep], rows[keep]
    order = np.argsort(rows, kind="stable")
    indptr = np.zeros(want.size + 1, dtype=np.int64)
    np.cumsum(np.bincount(rows, minlength=want.size), out=indptr[1:])
    return Lists(indptr, agents[order].astype(np.int64), int(lab.shape[0]))

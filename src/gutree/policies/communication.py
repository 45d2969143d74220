"""Communication graphs of the explorers: neighbourhoods, components, diameters, rounds.

Paper, appendix "Relative Definitions": *partial communication* shares information only
with the agents in the sensing (observable) range, i.e. along the observation graph;
*full communication* uses a completely connected graph and exchanges data "until the
group reaches Information Equilibrium" (every member holds the same information). On a
graph of diameter ``D`` flooding reaches information equilibrium after ``D`` rounds; on
the complete graph ``D = 1``: one round.

All functions are pure and take boolean adjacency matrices without self loops, as the
simulator's :class:`~gutree.domain.explore.policy.ExplorerView` provides them.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]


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
    rounds = np.zeros(live.shape[0], dtype=np.int64)
    if live.any():
        diam = np.zeros(int(labels.max()) + 1, dtype=np.int64)
        np.maximum.at(diam, labels[live], ecc[live])
        rounds[live] = diam[labels[live]]
    return labels, rounds


def complete_graph(alive: BoolArray) -> BoolArray:
    """The complete communication graph over the living agents (no self loops)."""
    live = np.asarray(alive, dtype=bool)
    g: BoolArray = live[:, None] & live[None, :]
    np.fill_diagonal(g, False)
    return g

"""Observation-graph components and flooding rounds, against scipy's csgraph."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, shortest_path

from gutree.policies.communication import (
    agreement_rounds,
    component_diameters,
    components,
    flooding,
)
from helpers.reference_dense import closed_neighbourhood, complete_graph


def _path(n: int) -> np.ndarray:
    g = np.zeros((n, n), bool)
    i = np.arange(n - 1)
    g[i, i + 1] = g[i + 1, i] = True
    return g


def test_path_and_isolated_agents() -> None:
    g = np.zeros((6, 6), bool)
    g[:4, :4] = _path(4)
    alive = np.array([True, True, True, True, True, False])
    labels, rounds = flooding(g, alive)
    assert labels.tolist() == [0, 0, 0, 0, 1, -1]
    assert rounds.tolist() == [3, 3, 3, 3, 0, 0]
    assert component_diameters(g, labels).tolist() == [3, 0]


def test_dead_agent_cuts_the_path() -> None:
    alive = np.array([True, True, False, True, True])
    labels = components(_path(5), alive)
    assert labels.tolist() == [0, 0, -1, 1, 1]


def test_complete_graph_has_diameter_one() -> None:
    alive = np.array([True, False, True, True])
    g = complete_graph(alive)
    assert not g.diagonal().any()
    _, rounds = flooding(g, alive)
    assert rounds.tolist() == [1, 0, 1, 1]


def test_closed_neighbourhood_includes_self_only_when_alive() -> None:
    nb = closed_neighbourhood(_path(3), np.array([True, True, False]))
    assert nb.tolist() == [[True, True, False], [True, True, False], [False, False, False]]


@given(st.integers(1, 14), st.integers(0, 2**32 - 1), st.floats(0.05, 0.6))
def test_matches_scipy(n: int, seed: int, p: float) -> None:
    rng = np.random.default_rng(seed)
    upper = np.triu(rng.random((n, n)) < p, 1)
    g = upper | upper.T
    alive = rng.random(n) < 0.85
    labels, rounds = flooding(g, alive)
    idx = np.flatnonzero(alive)
    assert np.all(labels[~alive] == -1) and np.all(rounds[~alive] == 0)
    if idx.size == 0:
        return
    sub = csr_matrix(g[np.ix_(idx, idx)])
    k, ref = connected_components(sub, directed=False)
    assert int(labels.max()) + 1 == k
    # same partition
    assert np.array_equal(
        labels[idx][:, None] == labels[idx][None, :], ref[:, None] == ref[None, :]
    )
    dist = shortest_path(sub, unweighted=True, directed=False)
    for c in range(k):
        members = ref == c
        d = dist[np.ix_(members, members)]
        assert np.all(rounds[idx][members] == int(d.max()))


def test_agreement_rounds_floods_only_informed_components() -> None:
    # components 0 (diameter 2, agent 1 informed) and 1 (diameter 1, nobody informed),
    # agent 2 dead, agent 5 alone
    labels = np.array([0, 0, -1, 1, 1, 2, 0])
    rounds = np.array([2, 2, 7, 1, 1, 0, 2])
    informed = np.array([False, True, True, False, False, False, False])
    got = agreement_rounds(labels, rounds, informed)
    assert got.tolist() == [2, 2, 0, 1, 1, 0, 2]  # the dead pay none, even if informed
    assert got.dtype == np.int64
    assert agreement_rounds(labels, rounds, np.zeros(7, bool)).tolist() == [1, 1, 0, 1, 1, 0, 1]
    dead = np.array([-1, -1])
    assert agreement_rounds(dead, np.array([3, 3]), np.array([True, True])).tolist() == [0, 0]

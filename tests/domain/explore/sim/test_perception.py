"""Perception is one predicate: the compiled functions agree with a plain numpy reference."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from gutree.domain.explore.sim.perception import contacts, graph, perceived_by_team, within


def _reference(a, alive_a, b, alive_b, radius):  # type: ignore[no-untyped-def]
    d2 = ((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)
    return (d2 <= radius * radius) & alive_a[:, None] & alive_b[None, :]


def _world(seed: int):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    n_e, n_a = int(rng.integers(0, 12)), int(rng.integers(0, 12))
    pos = rng.uniform(0, 60, (n_e + n_a, 2))
    if n_e and n_a and rng.random() < 0.5:  # an alien exactly at the sensing range
        pos[n_e] = pos[0] + np.array([15.0, 0.0])
    return pos, rng.random(n_e + n_a) < 0.8, n_e


@settings(max_examples=200)
@given(st.integers(0, 2**32 - 1))
def test_compiled_perception_equals_the_numpy_reference(seed: int) -> None:
    pos, alive, n_e = _world(seed)
    e, a = slice(0, n_e), slice(n_e, None)
    ref = _reference(pos[e], alive[e], pos[a], alive[a], 15.0)
    assert np.array_equal(within(pos[e], alive[e], pos[a], alive[a], 15.0), ref)
    assert np.array_equal(perceived_by_team(pos, alive, n_e, 15.0**2), ref.any(axis=0))
    seen, sees = np.zeros(len(pos) - n_e, bool), np.zeros(len(pos) - n_e, bool)
    now = np.zeros(max(n_e, 1), bool)
    contacts(pos, alive, n_e, 15.0**2, 30.0**2, seen, sees, now)
    assert np.array_equal(seen, ref.any(axis=0))
    assert np.array_equal(sees, _reference(pos[e], alive[e], pos[a], alive[a], 30.0).any(axis=0))
    assert np.array_equal(now[:n_e], ref.any(axis=1))
    g = graph(pos[e], alive[e], 40.0).dense()
    expected = _reference(pos[e], alive[e], pos[e], alive[e], 40.0)
    np.fill_diagonal(expected, False)
    assert np.array_equal(g, expected) and np.array_equal(g, g.T)

"""Perception's contacts when the two sides stand apart (a large world walking towards the
aliens): the bounding-box test that skips the grid gives what the all-pairs loop gives."""

from __future__ import annotations

import numpy as np
import pytest

import helpers.reference_allpairs as ref
from gutree.domain.explore.sim import perception


@pytest.mark.parametrize("seed", range(40))
def test_contacts_of_sides_about_a_range_apart_equal_the_all_pairs_loop(seed: int) -> None:
    rng = np.random.default_rng(np.random.SeedSequence([31, seed]))
    n_e, n_a = (int(rng.integers(40, 400)) for _ in range(2))
    e_range, a_range = float(rng.uniform(1.0, 40.0)), float(rng.uniform(1.0, 40.0))
    reach = max(e_range, a_range)
    explorers = rng.uniform(0.0, 200.0, (n_e, 2))
    aliens = rng.uniform(0.0, 200.0, (n_a, 2))
    axis = int(rng.integers(2))
    # the aliens' nearest edge just beyond, at or just within the reach of the explorers'
    gap = reach * float(rng.choice([1.0 + 1e-12, 1.0, 1.0 - 1e-12, 1.5, 0.5]))
    aliens[:, axis] += explorers[:, axis].max() - aliens[:, axis].min() + gap
    if seed % 2:
        aliens[np.argmin(aliens[:, axis]), axis] = explorers[:, axis].max() + reach  # exactly
    pos = np.concatenate([explorers, aliens])
    alive = rng.random(n_e + n_a) < 0.97
    got = [np.zeros(n_a, bool), np.zeros(n_a, bool), np.zeros(n_e, bool)]
    want = [np.zeros(n_a, bool), np.zeros(n_a, bool), np.zeros(n_e, bool)]
    perception.contacts(pos, alive, n_e, e_range**2, a_range**2, *got)
    ref.contacts(pos, alive, n_e, e_range**2, a_range**2, *want)
    assert all(np.array_equal(g, x) for g, x in zip(got, want, strict=True))


def test_the_sides_apart_are_seen_apart_and_touching_sides_are_not() -> None:
    pos = np.array([[0.0, 0.0], [10.0, 0.0], [40.0, 0.0], [55.0, 0.0]])
    alive = np.ones(4, dtype=bool)
    assert perception._apart(pos, alive, 2, 29.9)  # 30 between the boxes
    assert not perception._apart(pos, alive, 2, 30.0)
    alive[2:] = False
    assert perception._apart(pos, alive, 2, 1e9)  # no living alien

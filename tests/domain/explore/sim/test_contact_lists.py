"""The bodies' contact lists kept from tick to tick push what fresh all-pairs passes push.

The tick loop keeps the lists while they hold every pair that may overlap
(``bodies.separate_listed``); here a crowd walks for many ticks (every agent a random step
a tick, now and then one a long jump, one dying) and each tick's separation with the kept lists is
compared, bit for bit, with the all-pairs passes of ``reference_allpairs`` on the same
positions.
"""

from __future__ import annotations

import numpy as np
import pytest

import helpers.reference_allpairs as ref
from gutree.domain.explore import ExploreConfig
from gutree.domain.explore.sim.params import INDEX, pack_params
from gutree.domain.explore.sim.rules.bodies import SKIN, contact_scratch, separate_listed


@pytest.mark.parametrize("seed", range(6))
def test_lists_kept_over_ticks_equal_the_all_pairs_passes(seed: int) -> None:
    rng = np.random.default_rng(np.random.SeedSequence([23, seed]))
    n = int(rng.integers(20, 400))
    n_e = int(rng.integers(1, n))
    side = 9.0 * np.sqrt(n)  # dense: contacts in every tick
    pos = rng.uniform(0.0, side, (n, 2))
    alive = np.ones(n, dtype=bool)
    p = pack_params(ExploreConfig())
    p[INDEX.map_width] = p[INDEX.map_height] = side
    none = np.zeros((0, 6, 2))
    first, others, home, meta = contact_scratch(n)
    kept = passes = 0
    for t in range(60):
        step = rng.normal(0.0, 0.05 * SKIN, (n, 2))
        if t % 10 == 3:  # now and then one farther than the margin allows
            step[rng.integers(n)] = 2.0 * SKIN
        pos = np.clip(pos + step, 0.0, side)
        if t % 15 == 7:  # now and then one dies
            alive[rng.integers(n)] = False
        made, before = meta[0] > 0, home.copy()
        got, want = pos.copy(), pos.copy()
        k1, others = separate_listed(got, alive, p, none, none, n_e, first, others, home, meta)
        k2 = ref.separate(want, alive, p, none, none, n_e)
        assert k1 == k2 and np.array_equal(got, want)
        kept += int(made and np.array_equal(before, home))  # the lists were reused
        passes += k1
        pos = got
    assert kept >= 10 and passes > 60  # the test covered reused lists and real pushes


def _pair_world(gap: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Two explorers and an alien in a row, ``gap`` between the explorers' surfaces."""
    p = pack_params(ExploreConfig())
    r = p[INDEX.explorer_body_radius]
    pos = np.array([[50.0, 50.0], [50.0 + 2 * r + gap, 50.0], [120.0, 50.0]])
    return pos, np.ones(3, dtype=bool), p, np.zeros((0, 6, 2))


def test_lists_are_made_again_once_an_agent_may_have_closed_an_unlisted_gap() -> None:
    pos, alive, p, none = _pair_world(gap=3 * SKIN)  # not listed: farther than the margin
    first, others, home, meta = contact_scratch(3)
    assert separate_listed(pos, alive, p, none, none, 2, first, others, home, meta)[0] == 0
    pos[1, 0] -= 3.5 * SKIN  # now they overlap
    want = pos.copy()
    k1, others = separate_listed(pos, alive, p, none, none, 2, first, others, home, meta)
    assert k1 == ref.separate(want, alive, p, none, none, 2) > 0
    assert np.array_equal(pos, want)


def test_a_death_makes_the_lists_again_and_the_dead_are_never_pushed() -> None:
    pos, alive, p, none = _pair_world(gap=0.5 * SKIN)  # listed
    first, others, home, meta = contact_scratch(3)
    separate_listed(pos, alive, p, none, none, 2, first, others, home, meta)
    alive[1] = False
    pos[1, 0] = pos[0, 0] + 1.0  # on top of the living one, but dead
    want = pos.copy()
    k1, others = separate_listed(pos, alive, p, none, none, 2, first, others, home, meta)
    assert k1 == ref.separate(want, alive, p, none, none, 2) == 0
    assert np.array_equal(pos, want)


@pytest.mark.parametrize("seed", range(3))
def test_a_team_walking_as_one_keeps_its_lists_and_meets_the_other_side_as_all_pairs(
    seed: int,
) -> None:
    """Explorers packed in a block walk as one (the same step every tick, a little jitter)
    into a block of aliens that stand still: the lists are kept over the walk (moves
    measured against each side's first agent) and every tick still pushes what the
    all-pairs passes push, the meeting of the two sides included."""
    rng = np.random.default_rng(np.random.SeedSequence([29, seed]))
    n_e, n_a = int(rng.integers(20, 80)), int(rng.integers(10, 40))
    p = pack_params(ExploreConfig())
    p[INDEX.map_width] = p[INDEX.map_height] = 400.0
    spacing = 2.0 * p[INDEX.explorer_body_radius] + 0.5
    team = np.array([[40.0 + spacing * (k % 8), 100.0 + spacing * (k // 8)] for k in range(n_e)])
    guards = np.array([[130.0 + 11.0 * (k % 5), 100.0 + 11.0 * (k // 5)] for k in range(n_a)])
    pos = np.vstack([team, guards])
    alive = np.ones(n_e + n_a, dtype=bool)
    none = np.zeros((0, 6, 2))
    first, others, home, meta = contact_scratch(n_e + n_a)
    kept = across = 0
    for _ in range(160):
        pos[:n_e] += np.array([0.6, 0.0]) + rng.normal(0.0, 0.002, (n_e, 2))
        made, before = meta[0] > 0, home.copy()
        got, want = pos.copy(), pos.copy()
        k1, others = separate_listed(got, alive, p, none, none, n_e, first, others, home, meta)
        k2 = ref.separate(want, alive, p, none, none, n_e)
        assert k1 == k2 and np.array_equal(got, want)
        kept += int(made and np.array_equal(before, home))
        across += int(not np.array_equal(got[n_e:], pos[n_e:]))  # an alien was pushed
        pos = got
    assert kept >= 40 and across >= 5  # long-kept lists on the walk, and the meeting


def test_lists_kept_between_calls_are_made_again_when_the_living_change_places() -> None:
    """The simulator keeps the lists from one run of ticks to the next, so they check the
    living by count and by the sum of their indices: one revived where another died (the
    same count) is seen, and the pushes are the all-pairs ones."""
    pos, alive, p, none = _pair_world(gap=3 * SKIN)  # the explorers: not listed
    pos = np.vstack([pos, [[50.0, 50.0]]])  # a fourth agent, an alien on the first, dead
    alive = np.array([True, True, True, False])
    first, others, home, meta = contact_scratch(4)
    separate_listed(pos, alive, p, none, none, 2, first, others, home, meta)
    alive[2], alive[3] = False, True  # the far alien dies, the one on explorer 0 lives
    want = pos.copy()
    k1, others = separate_listed(pos, alive, p, none, none, 2, first, others, home, meta)
    assert k1 == ref.separate(want, alive, p, none, none, 2) > 0
    assert np.array_equal(pos, want)

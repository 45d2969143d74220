"""Knowledge readings (``gutree.policies.readings``): what a decider counts as its n and m."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, Simulator
from gutree.domain.explore.config import LOCAL_READINGS, NC_READINGS
from gutree.policies.communication import closed_lists
from gutree.policies.readings import known_aliens, member_rows, parts

# explorers 0 and 1 perceive each other (10 apart); explorer 2 is alone; alien 0 is near
# explorer 0 only, alien 1 near explorer 1 only; alien 1 targets explorer 1.
EXPLORERS = [(40.0, 30.0), (40.0, 40.0), (40.0, 100.0)]
ALIENS = [(50.0, 25.0), (50.0, 45.0)]


def _view():  # type: ignore[no-untyped-def]
    cfg = ExploreConfig.explore_v0(n_explorers=3, n_aliens=2)
    sim = Simulator(cfg, None, None, 0)
    sim.place_agents(EXPLORERS, ALIENS)
    sim.state.target[3 + 1] = 1  # alien 1 (agent 4) targets explorer 1
    view = sim.explorer_view()
    return view, closed_lists(view.observation_graph, np.asarray(view.alive))


@pytest.mark.parametrize(
    ("m", "expected"),
    [
        ("perceived", [[True, False], [False, True], [False, False]]),
        ("own", [[True, False], [False, True], [False, False]]),
        ("shared", [[True, True], [True, True], [False, False]]),
        ("engaging", [[False, False], [False, True], [False, False]]),
    ],
)
def test_each_m_reading_counts_its_aliens(m: str, expected: list[list[bool]]) -> None:
    view, local = _view()
    assert known_aliens(view, local, m).tolist() == expected


@pytest.mark.parametrize(("n", "sizes"), [("neighbours", [2, 2]), ("self", [1, 1])])
def test_each_n_reading_counts_its_explorers(n: str, sizes: list[int]) -> None:
    view, local = _view()
    rows = member_rows(local, n, np.array([0, 1]), view.n_explorers)
    assert rows.sizes.tolist() == sizes
    assert all(0 in rows.indices[rows.indptr[0] : rows.indptr[1]] for _ in [0])


def test_the_declared_readings_are_well_formed_and_the_first_is_explore_v1s() -> None:
    for reading in NC_READINGS + LOCAL_READINGS:
        n, m = parts(reading)
        assert n in ("neighbours", "self") and m in ("perceived", "own", "shared", "engaging")
    v1 = ExploreConfig.explore_v1()
    assert (v1.nc_reading, v1.local_reading) == (NC_READINGS[0], LOCAL_READINGS[0])
    assert (v1.nc_events, v1.local_events) == ("team", "team")

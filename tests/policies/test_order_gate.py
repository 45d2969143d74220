"""OrderBuilder.build's gating, compiled explorer by explorer (orders._gate), is the rule
the module docstring states, written here with whole arrays: random teams, needs, orders
in force and retreats, with and without the retreat hold."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gutree.domain.explore.codes import ADVANCE, ATTACK, DEFEND, PATROL, RETREAT
from gutree.needs import NeedsConfig
from gutree.needs.hierarchy import BASIC_UNMET, SAFETY_UNMET, needs_levels
from gutree.policies.orders import OrderBuilder


def _by_arrays(view, formation, target, group, comm, needs):  # type: ignore[no-untyped-def]
    """The gating with arrays (the rule as it was first written)."""
    alive = np.asarray(view.alive, dtype=bool)
    move = np.full(view.n_explorers, ADVANCE, dtype=np.int64)
    level = needs_levels(view.hp, view.energy, needs)
    engaged = alive & (target >= 0)
    safety = engaged & (level == SAFETY_UNMET)
    basic = engaged & (level == BASIC_UNMET)
    formation[safety | basic] = DEFEND
    move[safety] = RETREAT
    if view.retreating is not None:
        held = alive & np.asarray(view.retreating, dtype=bool) & ~safety
        formation[held] = view.formation[held]
        target[held] = view.target[held]
        group[held] = view.group[held]
        move[held] = RETREAT
    dead = ~alive
    formation[dead], target[dead], group[dead], comm[dead] = PATROL, -1, 0, 0
    return formation, target, group, comm, move


@pytest.mark.parametrize("hold", [False, True])
def test_gate_is_the_array_rule(make_view, hold: bool) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(np.random.SeedSequence([41, hold]))
    needs = NeedsConfig()
    seen = {"safety": 0, "basic": 0, "held": 0, "dead": 0}
    for _ in range(200):
        n, m = int(rng.integers(1, 12)), int(rng.integers(1, 6))
        view = make_view(rng.uniform(0, 60, (n, 2)), rng.uniform(0, 60, (m, 2)),
                         hp=rng.choice([5.0, 25.0, 80.0, 100.0], n),
                         energy=rng.choice([5.0, 15.0, 60.0, 100.0], n),
                         alive=rng.random(n) < 0.85)  # fmt: skip
        view = dataclasses.replace(
            view,
            formation=rng.integers(0, 3, n), target=rng.integers(-1, m, n),
            group=rng.integers(0, 3, n),
            retreating=(rng.random(n) < 0.3) if hold else None,
        )  # fmt: skip
        out = OrderBuilder(view)
        out.formation[:] = rng.choice([ATTACK, DEFEND, PATROL], n)
        out.target[:] = rng.integers(-1, m, n)
        out.group[:] = rng.integers(0, 3, n)
        out.comm[:] = rng.integers(0, 3, n)
        want = _by_arrays(view, out.formation.copy(), out.target.copy(), out.group.copy(),
                          out.comm.copy(), needs)  # fmt: skip
        got = out.build(needs)
        for name, w in zip(("formation", "target", "group", "comm_rounds", "move"), want,
                           strict=True):  # fmt: skip
            assert getattr(got, name).tolist() == w.tolist(), name
        level = needs_levels(view.hp, view.energy, needs)
        engaged = view.alive & (want[1] >= 0)
        seen["safety"] += int((engaged & (level == SAFETY_UNMET)).sum())
        seen["basic"] += int((engaged & (level == BASIC_UNMET)).sum())
        seen["dead"] += int((~view.alive).sum())
        seen["held"] += int(hold and (view.alive & view.retreating).sum())
    assert seen["safety"] and seen["basic"] and seen["dead"]
    assert bool(seen["held"]) == hold

"""Properties of the orders on random views: validity, agreement, communication."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from gutree.policies import EXPLORER_POLICIES, make_explorer_policy
from gutree.policies.communication import flooding
from gutree.policies.knowledge import local_aliens
from helpers.reference_dense import closed_neighbourhood


def _random_view(make_view, seed: int):
    rng = np.random.default_rng(seed)
    n_e, n_a = int(rng.integers(1, 9)), int(rng.integers(1, 7))
    pos = rng.uniform([40, 60], [90, 100], (n_e, 2))
    apos = rng.uniform([40, 60], [100, 100], (n_a, 2))
    return make_view(
        pos,
        apos,
        alien_hp=rng.uniform(1, 100, n_a),
        hp=rng.uniform(1, 100, n_e),
        energy=rng.uniform(0, 100, n_e),
        alien_energy=rng.uniform(0, 100, n_a),
        hp_uc=rng.uniform(0, 0.5, (n_e, n_a)) * (rng.random((n_e, n_a)) < 0.4),
        hp_asc=float(rng.uniform(0, 50)),
        alive=rng.random(n_e) < 0.9,
    )


@settings(max_examples=25)
@given(st.integers(0, 2**32 - 1), st.sampled_from(["complete", "linear", "poly", "learned"]))
def test_orders_respect_each_policys_contract(make_view, seed: int, info: str) -> None:
    view = _random_view(make_view, seed)
    alive = np.asarray(view.alive)
    live = np.flatnonzero(alive)
    for name in EXPLORER_POLICIES:
        pol = make_explorer_policy(name, info)
        orders = pol.decide(view, np.random.default_rng(seed))
        orders.validate(view.n_explorers, view.n_aliens)
        t = orders.target
        # targets are living aliens known to someone; the dead do nothing
        assert np.all(view.alien_alive[t[t >= 0]])
        assert np.all(t[~alive] == -1) and np.all(orders.comm_rounds[~alive] == 0)
        if name == "gut-nc":
            assert np.all(orders.comm_rounds == 0)
            assert all(view.perceived[i, t[i]] for i in live if t[i] >= 0)  # own perception
        if name == "gut-fc" and live.size:
            assert np.all(orders.comm_rounds[live] == 1)
            engaged = live[t[live] >= 0]
            pairs = {(int(orders.group[i]), int(t[i])) for i in engaged}
            assert len(pairs) == len({g for g, _ in pairs})  # one target a group
            assert np.all(t[live] >= 0) == bool(view.alien_alive.any())
        if name == "gut-pc":
            labels, rounds = flooding(view.observation, alive)
            local = closed_neighbourhood(view.observation, alive)
            knows = local_aliens(view, local).any(axis=1) & alive
            for i in live:  # the diameter where someone knows an alien, else one round
                informed = knows[labels == labels[i]].any()
                assert orders.comm_rounds[i] == (rounds[i] if informed else min(rounds[i], 1))
            for c in set(labels[live].tolist()):
                comp = live[labels[live] == c]
                pairs = {(int(orders.group[i]), int(t[i])) for i in comp}
                assert len(pairs) == len({g for g, _ in pairs})

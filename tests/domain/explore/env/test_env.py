"""The PettingZoo face of the Explore domain (``gutree.domain.explore.env``)."""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test, render_test

from gutree.domain.explore import ATTACK, DEFEND, PATROL, RETREAT
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.env.episode import COST_FIELDS, REASONS, end_reason
from gutree.domain.explore.env.observations import EnvParams, pack_env_params
from gutree.domain.explore.env.parallel import env as aec_env
from gutree.domain.explore.env.parallel import parallel_env
from gutree.domain.explore.env.spaces import N_ALLY, N_ENEMY, N_OWN, EnvConfig
from gutree.errors import ConfigError

SMALL = {"n_explorers": 6, "n_aliens": 6}


def _random_actions(env, rng):  # type: ignore[no-untyped-def]
    return {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}


def test_parallel_api_explorers() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the API test warns on convention breaches
        parallel_api_test(parallel_env(config=SMALL, ticks_per_step=16), num_cycles=400)


def test_parallel_api_both_sides_team_perception() -> None:
    e = parallel_env(config=SMALL, learnable="both", perception="team", ticks_per_step=16)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_api_test(e, num_cycles=400)


def test_parallel_seed_test() -> None:
    parallel_seed_test(lambda: parallel_env(config=SMALL, learnable="both"), num_cycles=50)


def test_aec_api() -> None:
    api_test(aec_env(config=SMALL, ticks_per_step=16), num_cycles=50)


def test_same_seed_same_episode_different_seed_differs() -> None:
    def episode(seed: int) -> list[np.ndarray]:
        e = parallel_env(config=SMALL, ticks_per_step=8)
        obs, _ = e.reset(seed=seed)
        rng = np.random.default_rng(123)
        out = [np.stack(list(obs.values())), e.state()]
        for _ in range(60):
            obs, *_ = e.step(_random_actions(e, rng))
            if not e.agents:
                break
            out += [np.stack(list(obs.values())), e.state()]
        return out

    a, b, c = episode(5), episode(5), episode(6)
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    assert not np.array_equal(a[1], c[1])  # aliens are scattered by the seed


def test_spaces_cached_and_contain_everything() -> None:
    e = parallel_env(config=SMALL, learnable="both", perception="team", ticks_per_step=8)
    obs, _ = e.reset(seed=1)
    rng = np.random.default_rng(0)
    for _ in range(150):
        assert e.state() in e.state_space
        for a, o in obs.items():
            assert e.observation_space(a) is e.observation_space(a)
            assert e.action_space(a) is e.action_space(a)
            assert o.dtype == np.float32 and o in e.observation_space(a), a
        obs, *_ = e.step(_random_actions(e, rng))
        if not e.agents:
            obs, _ = e.reset()


def _reference_obs(e, name: str) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Observation of one agent recomputed with plain numpy from the documented layout."""
    s, w, o = e.simulator.state, e.config, e.options
    n_e = w.n_explorers
    g = int(name.split("_")[1]) + (0 if name.startswith("explorer") else n_e)
    side = int(g >= n_e)
    r = w.explorer_sensing_range if side == 0 else w.alien_sensing_range
    row = np.zeros(o.obs_dim)
    p = s.pos[g]
    row[:6] = [p[0] / w.map_width, p[1] / w.map_height, s.hp[g] / w.initial_hp,
               s.energy[g] / w.initial_energy, (w.treasure_x - p[0]) / w.map_width,
               (w.treasure_y - p[1]) / w.map_height]  # fmt: skip
    if side == 0:
        row[6:10] = [s.formation[g] == PATROL, s.formation[g] == ATTACK,
                     s.formation[g] == DEFEND, s.move[g] == RETREAT]  # fmt: skip
    t = s.target[g]
    tg = -1 if t < 0 else (t + n_e if side == 0 else t)
    row[10] = tg >= 0 and s.alive[tg]
    row[11] = min(1.0, s.tick / w.step_limit)
    row[12] = side
    base = N_OWN
    for block, k, width in ((0, o.k_allies, N_ALLY), (1, o.k_enemies, N_ENEMY)):
        same = (np.arange(w.n_agents) >= n_e) == bool(side)
        cand = np.flatnonzero(s.alive & (same if block == 0 else ~same))
        cand = cand[cand != g]
        diff = s.pos[cand] - p
        d = diff[:, 0] ** 2 + diff[:, 1] ** 2  # squared, as the kernel ranks (exact ties)
        cand, d = cand[d <= r * r], d[d <= r * r]
        for slot, j in enumerate(cand[np.argsort(d, kind="stable")][:k]):
            c = base + slot * width
            row[c : c + 5] = [1.0, (s.pos[j, 0] - p[0]) / r, (s.pos[j, 1] - p[1]) / r,
                              s.hp[j] / w.initial_hp, s.energy[j] / w.initial_energy]  # fmt: skip
            if block == 1:
                row[c + 5] = j == tg
        base += k * width
    return row


def test_observations_match_documented_layout() -> None:
    e = parallel_env(learnable="both", k_allies=3, k_enemies=4, ticks_per_step=20)
    obs, _ = e.reset(seed=3)
    rng = np.random.default_rng(1)
    checked_enemy = False
    for _ in range(120):
        for a, o in obs.items():
            if e.simulator.state.alive[e._slot[a]]:
                np.testing.assert_allclose(o, _reference_obs(e, a), rtol=1e-6, atol=1e-6)
                checked_enemy |= bool(o[N_OWN + 3 * N_ALLY] == 1.0)
        obs, *_ = e.step(_random_actions(e, rng))
        if not e.agents:
            break
    assert checked_enemy  # the enemy block was exercised, not only padding


def test_actions_become_the_documented_orders() -> None:
    e = parallel_env(ticks_per_step=1)
    e.reset(seed=0)
    s = e.simulator.state
    n_e = e.config.n_explorers
    while not e.simulator.done:  # advance until someone perceives an alien
        e.step(dict.fromkeys(e.agents, 0))
        diff = s.pos[:n_e, None, :] - s.pos[None, n_e:, :]
        seen = diff[..., 0] ** 2 + diff[..., 1] ** 2 <= e.config.explorer_sensing_range**2
        seen &= s.alive[None, n_e:]
        if seen.any():
            break
    i = int(np.flatnonzero(seen.any(axis=1))[0])
    acts = dict.fromkeys(e.agents, 9)  # everyone retreats ...
    acts[f"explorer_{i}"] = 3  # ... but i: Attack, highest attack ability (= energy)
    energy_before = s.energy[n_e:].copy()
    e.step(acts)
    cand = np.flatnonzero(seen[i])
    expected = cand[np.argmin(-energy_before[cand])]  # first = lowest index on ties
    assert s.formation[i] == ATTACK and s.target[i] == expected and s.group[i] == 1
    others = np.arange(n_e) != i
    assert (s.move[:n_e][others] == RETREAT).all() and (s.target[:n_e][others] == -1).all()
    e.step(dict.fromkeys(e.agents, 0))
    assert (s.formation[:n_e] == PATROL).all() and (s.target[:n_e] == -1).all()


def test_reward_is_the_documented_formula() -> None:
    cfg = {"hp_cost": 2.0, "energy_cost": 3.0, "kill_reward": 5.0, "win_reward": 7.0}
    e = parallel_env(config=SMALL, learnable="both", ticks_per_step=16, **cfg)
    e.reset(seed=2)
    s, w, n_e = e.simulator.state, e.config, e.config.n_explorers
    rng = np.random.default_rng(4)
    total = 0.0
    while e.agents:
        hp0, en0, al0 = s.hp.copy(), s.energy.copy(), s.alive.copy()
        _, rew, *_ = e.step(_random_actions(e, rng))
        kills_a = int((al0[n_e:] & ~s.alive[n_e:]).sum())
        kills_e = int((al0[:n_e] & ~s.alive[:n_e]).sum())
        for a, r in rew.items():
            g = e._slot[a]
            want = -2.0 * (hp0[g] - s.hp[g]) / w.initial_hp
            want -= 3.0 * (en0[g] - s.energy[g]) / w.initial_energy
            want += 5.0 * (kills_a if g < n_e else kills_e)
            if e.simulator.done:
                want += 7.0 * (e.simulator.won == (g < n_e))
            assert r == pytest.approx(want, abs=1e-9)
            total += r
    assert total != 0.0


def test_dead_agents_leave_and_truncation_at_max_cycles() -> None:
    e = parallel_env(config=SMALL, ticks_per_step=32)
    e.reset(seed=3)  # a seed whose explore_v1 episode has deaths before its end
    rng = np.random.default_rng(0)
    gone: set[str] = set()
    saw_death = False
    while e.agents:
        _, _, term, trunc, _ = e.step(_random_actions(e, rng))
        assert not gone & set(term)
        for a in term:
            if term[a] or trunc[a]:
                gone.add(a)
            if term[a] and not e.simulator.done:
                saw_death = True
                assert not e.simulator.state.alive[e._slot[a]]
    assert gone == set(e.possible_agents)
    assert saw_death  # this seeded episode has deaths before its end
    e = parallel_env(config=SMALL, max_cycles=5)
    e.reset(seed=0)
    for _ in range(5):
        _, _, term, trunc, _ = e.step(dict.fromkeys(e.agents, 0))
    assert all(trunc.values()) and not any(term.values()) and e.agents == []


def test_both_sides_learnable_aliens_follow_their_actions() -> None:
    e = parallel_env(config=SMALL, learnable="both", ticks_per_step=8)
    obs, _ = e.reset(seed=0)
    assert {a.split("_")[0] for a in obs} == {"explorer", "alien"}
    s, n_e = e.simulator.state, e.config.n_explorers
    for _ in range(30):  # aliens hold: never a target, never a step
        pos_a = s.pos[n_e:].copy()
        e.step({a: 0 for a in e.agents})
        assert (s.target[n_e:] == -1).all() and np.array_equal(s.pos[n_e:], pos_a)
    for _ in range(300):  # explorers advance, aliens chase their nearest explorer
        e.step({a: (1 if a.startswith("alien") else 0) for a in e.agents})
        if (s.target[n_e:] >= 0).any() or not e.agents:
            break
    j = int(np.flatnonzero(s.target[n_e:] >= 0)[0])
    assert s.mode[n_e + j] == 0  # Independent
    assert e.simulator.result().alien_policy == "external"


def test_aliens_learnable_only() -> None:
    e = parallel_env(config=SMALL, learnable="aliens")
    obs, _ = e.reset(seed=0)
    assert sorted(obs) == [f"alien_{j}" for j in range(6)]
    assert e.simulator.result().policy == "nearest"


def test_bad_input_is_rejected() -> None:
    with pytest.raises(ConfigError, match=r"EnvConfig: unknown key"):
        parallel_env(colour="red")
    with pytest.raises(ConfigError, match=r"EnvConfig\.learnable"):
        parallel_env(learnable="nobody")
    with pytest.raises(ConfigError, match=r"EnvConfig\.ticks_per_step"):
        EnvConfig(ticks_per_step=0)
    with pytest.raises(ValueError, match=r"render_mode: must be None or one of \('human', "
                       r"'rgb_array'\), got 'ansi'"):  # fmt: skip
        parallel_env(render_mode="ansi")
    e = parallel_env(config=SMALL)
    e.reset(seed=0)
    with pytest.raises(ValueError, match=r"explorer actions must be integers in \[0, 9\]"):
        e.step({"explorer_0": 10})


def test_render_rgb_array_frames() -> None:
    e = parallel_env(config=SMALL, render_mode="rgb_array", ticks_per_step=40)
    e.reset(seed=0)
    first = e.render()
    assert first is not None and first.dtype == np.uint8 and first.ndim == 3
    assert first.shape[2] == 3
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 5  # not blank
    for _ in range(10):
        e.step(dict.fromkeys(e.agents, 0))
    later = e.render()
    assert later is not None and later.shape == first.shape
    assert not np.array_equal(first, later)
    assert parallel_env(config=SMALL).render() is None


def test_ten_thousand_random_steps() -> None:
    e = parallel_env(config=SMALL, learnable="both", ticks_per_step=4)
    e.reset(seed=11)
    for a in e.possible_agents:
        e.action_space(a).seed(7)
    episodes = 0
    for _ in range(10_000):
        _, rew, _, _, _ = e.step({a: e.action_space(a).sample() for a in e.agents})
        assert all(np.isfinite(r) for r in rew.values())
        if not e.agents:
            episodes += 1
            e.reset()
    assert episodes >= 1


@pytest.mark.parametrize("perception", ["own", "team"])
def test_communication_charged_only_on_order_changes_with_team_perception(
    perception: str,
) -> None:
    e = parallel_env(config=SMALL, perception=perception, comm_rounds=2, ticks_per_step=1)
    e.reset(seed=0)
    rounds = []
    for action in (0, 9, 9, 0):
        e.step(dict.fromkeys(e.agents, action))
        rounds.append(e.simulator.result().communication_rounds)
    per_change = 2 * 6 if perception == "team" else 0
    assert rounds == [0, per_change, per_change, 2 * per_change]


# ------------------------------------------------------------------ episode end infos
def _episode(config: dict[str, float], action: int, **options: object):  # type: ignore[no-untyped-def]
    """Run one seeded episode with a constant action; the env and every step's infos."""
    e = parallel_env(config=config, **options)
    e.reset(seed=0)
    steps = []
    while e.agents:
        *_, infos = e.step(dict.fromkeys(e.agents, action))
        steps.append(infos)
    return e, steps


@pytest.mark.parametrize(
    ("config", "action", "options", "reason"),
    [
        ({"n_explorers": 3, "n_aliens": 1}, 0, {"ticks_per_step": 32}, "treasure"),
        ({"n_explorers": 2, "n_aliens": 10}, 1, {"ticks_per_step": 32}, "all dead"),
        ({"n_explorers": 3, "n_aliens": 3, "initial_energy": 1.0}, 0, {"ticks_per_step": 32},
         "out of energy"),
        ({"n_explorers": 3, "n_aliens": 3, "step_limit": 50}, 9, {"ticks_per_step": 8},
         "step limit"),
        ({"n_explorers": 3, "n_aliens": 3}, 0, {"max_cycles": 4}, "max cycles"),
    ],
)  # fmt: skip
def test_the_last_infos_carry_the_outcome_and_the_costs(
    config: dict[str, float], action: int, options: dict[str, object], reason: str
) -> None:
    e, steps = _episode(config, action, **options)
    assert all(info == {} for infos in steps[:-1] for info in infos.values())
    record = e.simulator.result().to_record()
    want = {"won": reason == "treasure", "reason": reason,
            **{name: record[name] for name in COST_FIELDS}}  # fmt: skip
    assert steps[-1] and all(info == want for info in steps[-1].values())
    assert want["explorer_energy_spent"] > 0.0


class _Trial:
    """A stand-in simulator: ``done`` and the ``result()`` fields :func:`end_reason` reads."""

    def __init__(self, done: bool, won: bool, timed_out: bool, alive: int) -> None:
        self.done = done
        self._r = type("R", (), {"won": won, "timed_out": timed_out, "explorers_alive": alive})

    def result(self) -> object:
        return self._r


def test_end_reasons_cover_every_way_an_episode_ends() -> None:
    cases = {
        (True, True, False, 3, False): "treasure",
        (True, False, False, 0, False): "all dead",
        (True, False, False, 2, False): "out of energy",
        (True, False, True, 2, True): "step limit",
        (False, False, False, 2, True): "max cycles",
        (False, False, False, 2, False): "no agents",
    }
    for (done, won, timed_out, alive, cut), reason in cases.items():
        assert end_reason(_Trial(done, won, timed_out, alive), cut) == reason  # type: ignore[arg-type]
    assert sorted(cases.values()) == sorted(REASONS)


# -------------------------------------------------------------------------- rendering
def test_render_human_shows_the_frame_in_a_window_without_blocking() -> None:
    import matplotlib

    matplotlib.use("Agg")  # no display in tests: the same calls draw into memory
    import matplotlib.pyplot as plt

    e = parallel_env(config=SMALL, render_mode="human", ticks_per_step=40)
    twin = parallel_env(config=SMALL, render_mode="rgb_array", ticks_per_step=40)
    e.reset(seed=0)
    twin.reset(seed=0)
    for _ in range(3):
        assert e.render() is None
        fig = e._viewer.figure
        shown = np.asarray(fig.axes[0].images[0].get_array())
        assert np.array_equal(shown, twin.render())
        e.step(dict.fromkeys(e.agents, 0))
        twin.step(dict.fromkeys(twin.agents, 0))
    assert e._viewer.figure is fig  # one window, updated in place
    e.close()
    assert not plt.fignum_exists(fig.number)


def test_pettingzoo_render_test_passes_in_every_mode() -> None:
    import matplotlib

    matplotlib.use("Agg")
    assert "human" in parallel_env().metadata["render_modes"]
    render_test(lambda render_mode=None: aec_env(config=SMALL, render_mode=render_mode))


# ----------------------------------------------------------------- named parameters
def test_the_env_vector_is_the_config_fields_by_name() -> None:
    world = ExploreConfig.explore_v0(map_width=250.0, treasure_y=7.0, initial_hp=90.0)
    q = pack_env_params(world)
    assert q.tolist() == [float(getattr(world, name)) for name in EnvParams._fields]
    assert set(EnvParams._fields) <= {f.name for f in dataclasses.fields(ExploreConfig)}

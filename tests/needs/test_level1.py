"""Level 1 (W): the dominance landscape of the default coefficients, team sums, w_rule."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gutree.games import solve
from gutree.needs import NeedsConfig, abilities, level1_matrix, winning_probability
from gutree.needs.winning import ATTACK, DEFEND

CFG = NeedsConfig()


def _matrix(e_e, hp_e, e_a, hp_a, cfg=CFG):  # type: ignore[no-untyped-def]
    e_e, hp_e = np.asarray(e_e, float), np.asarray(hp_e, float)
    e_a, hp_a = np.asarray(e_a, float), np.asarray(hp_a, float)
    t_e, r_e = abilities(e_e, hp_e, "explorer", cfg)
    t_a, r_a = abilities(e_a, hp_a, "alien", cfg)
    mask = np.ones((1, e_e.size), dtype=bool)
    return level1_matrix(
        t_e[None], r_e[None], mask, t_a.mean()[None], r_a.mean()[None], np.array([e_a.size]), cfg
    )[0]


def _expected_rows(ratio: float) -> tuple[int, int]:
    """(explorers' dominant, aliens' dominant) strategy by band, derived by hand:
    explorers prefer Attack iff a2*gamma_e > a3*delta_e (a2 > 2*a3); aliens (minimising
    W) prefer Attack iff a4*gamma_m > a5*delta_m."""
    if ratio <= 1 / 5:
        return ATTACK, DEFEND  # 1.3 > 1.0;   0.8*0.0107 < 1.3*0.0143
    if ratio <= 1 / 3:
        return DEFEND, DEFEND  # 0.3 < 1.0;   1.0*0.0107 < 0.8*0.0143
    if ratio <= 4 / 9:
        return ATTACK, ATTACK  # 1.1 > 0.6;   1.3*0.0107 > 0.8*0.0143
    return DEFEND, ATTACK  # 0.9 < 1.4;   1.1*0.0107 > 0.6*0.0143


agents = st.lists(st.floats(1.0, 100.0), min_size=1, max_size=12)


@settings(max_examples=150)
@given(e_e=agents, e_a=agents, data=st.data())
def test_default_coefficients_give_a_dominant_strategy_per_band(e_e, e_a, data) -> None:  # type: ignore[no-untyped-def]
    hp_e = data.draw(st.lists(st.floats(1.0, 100.0), min_size=len(e_e), max_size=len(e_e)))
    hp_a = data.draw(st.lists(st.floats(1.0, 100.0), min_size=len(e_a), max_size=len(e_a)))
    w = _matrix(e_e, hp_e, e_a, hp_a)
    row, col = _expected_rows(len(e_a) / len(e_e))
    other_row, other_col = 1 - row, 1 - col
    # strict dominance for each side, whatever the energies (energy factors out)
    assert np.all(w[row, :] > w[other_row, :])
    assert np.all(w[:, col] < w[:, other_col])
    eq = solve(w)
    assert eq.is_pure and eq.row_strategy[row] == 1.0 and eq.col_strategy[col] == 1.0


def test_explorers_always_defend_above_four_ninths() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(3))
    for n, m in [(20, 30), (25, 25), (30, 20), (9, 5), (1, 1), (1, 7)]:
        assert m / n > 4 / 9
        w = _matrix(
            rng.uniform(5, 100, n),
            rng.uniform(5, 100, n),
            rng.uniform(5, 100, m),
            rng.uniform(5, 100, m),
        )
        assert np.all(w[DEFEND] > w[ATTACK])


def test_energy_hp_model_makes_level1_depend_on_the_state() -> None:
    cfg = NeedsConfig(ability_model="energy-hp")
    # m/n = 1 (> 4/9): with HP low and energy high, explorers' attack outweighs defence
    low_hp = _matrix([100.0] * 4, [5.0] * 4, [50.0] * 4, [50.0] * 4, cfg)
    high_hp = _matrix([10.0] * 4, [100.0] * 4, [50.0] * 4, [50.0] * 4, cfg)
    assert np.all(low_hp[ATTACK] > low_hp[DEFEND])
    assert np.all(high_hp[DEFEND] > high_hp[ATTACK])


def test_team_payoff_is_the_mean_of_members_w_not_the_pooled_w() -> None:
    e = np.array([10.0, 100.0])
    t, r = abilities(e, e, "explorer", CFG)
    members = [
        float(
            winning_probability(t[i] * 2 / 3, r[i] * 4 / 3, 1.07 * 4 / 3, 1.43 * 2 / 3, 2, 3, CFG)
        )
        for i in range(2)
    ]
    mask = np.ones((1, 2), dtype=bool)
    raw = NeedsConfig(w_rule="raw")
    team = level1_matrix(
        t[None], r[None], mask, np.array([1.07]), np.array([1.43]), np.array([3.0]), raw
    )[0]
    assert team[DEFEND, ATTACK] == pytest.approx(np.mean(members), rel=1e-12)
    pooled = level1_matrix(
        t[None],
        r[None],
        mask,
        np.array([1.07]),
        np.array([1.43]),
        np.array([3.0]),
        NeedsConfig(w_rule="raw", pooled=True),
    )[0]
    # m/n = 1.5 > 1: W is convex in the abilities, so the pooled value is lower
    assert pooled[DEFEND, ATTACK] < team[DEFEND, ATTACK]


def test_normalise_keeps_values_in_unit_interval_and_the_equilibrium() -> None:
    # a strong team: W > 1 in every cell
    e_e, e_a = [100.0] * 10, [5.0] * 3
    raw = _matrix(e_e, e_e, e_a, e_a, NeedsConfig(w_rule="raw"))
    norm = _matrix(e_e, e_e, e_a, e_a)
    assert raw.max() > 1.0
    assert norm.max() == pytest.approx(1.0) and norm.min() > 0
    np.testing.assert_allclose(norm * raw.max(), raw, rtol=1e-12)
    a, b = solve(raw), solve(norm)
    np.testing.assert_allclose(a.row_strategy, b.row_strategy)
    np.testing.assert_allclose(a.col_strategy, b.col_strategy)


def test_squash_is_strictly_monotone_and_clip_ties() -> None:
    e_e, e_a = [100.0] * 10, [5.0] * 3
    sq = _matrix(e_e, e_e, e_a, e_a, NeedsConfig(w_rule="squash"))
    raw = _matrix(e_e, e_e, e_a, e_a, NeedsConfig(w_rule="raw"))
    assert np.all(sq < 1) and np.array_equal(np.argsort(sq, axis=None), np.argsort(raw, axis=None))
    clip = _matrix(e_e, e_e, e_a, e_a, NeedsConfig(w_rule="clip"))
    assert np.all(clip == 1.0)  # every cell ties: the ordering is lost

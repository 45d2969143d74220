"""The Explore GUT: structure, utilities against a per-unit oracle, decisions."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from gutree.domain.explore.gut.decision import ExploreDecision
from gutree.domain.explore.gut.features import explore_features
from gutree.domain.explore.gut.levels import build_explore_gut, decide_explore
from gutree.domain.explore.gut.summary import KnowledgeSummary, load_summaries, stack
from gutree.needs import NeedsConfig, area_scale, energy_cost_closed, hp_cost_closed
from gutree.tree import check_tree, node_count_formula

EXAMPLE = Path(__file__).resolve().parents[4] / "examples" / "summary.json"
CFG = NeedsConfig()


def _random_summary(rng: np.random.Generator, n: int, m: int) -> KnowledgeSummary:
    def side(k: int, first: int) -> list[dict[str, float]]:
        return [
            {
                "id": first + i,
                "x": float(rng.uniform(-50, 50)),
                "y": float(rng.uniform(-50, 50)),
                "hp": float(rng.uniform(1, 100)),
                "energy": float(rng.uniform(1, 100)),
            }
            for i in range(k)
        ]

    return KnowledgeSummary.from_dict({"explorers": side(n, 0), "aliens": side(m, 100)})


def _oracle_units(s: KnowledgeSummary, cfg: NeedsConfig) -> tuple[np.ndarray, np.ndarray]:
    """Level-2 (4, 3, 3) and level-3 (36, 3, 2) payoffs, one unit and agent at a time."""
    ex, al = s.explorers, s.aliens
    n, m = s.n, s.m
    dist = np.array([[np.hypot(*(ex.xy[i] - al.xy[j])) for j in range(m)] for i in range(n)])
    t_e, t_a = cfg.explorer_gamma * ex.energy, cfg.alien_gamma * al.energy
    tr_e = (cfg.explorer_gamma + cfg.explorer_delta) * ex.energy
    tr_a = (cfg.alien_gamma + cfg.alien_delta) * al.energy
    mean_d = dist.mean(axis=0)
    alien_pick = [
        min(range(m), key=lambda j: (mean_d[j], j)),
        min(range(m), key=lambda j: (t_a[j], j)),
        min(range(m), key=lambda j: (-t_a[j], j)),
    ]
    low, high = int(np.argmin(t_e)), int(np.argmax(t_e))
    explorer_pick = [[int(np.argmin(dist[:, j])) for j in range(m)], [low] * m, [high] * m]
    sign = -1.0 if cfg.utility_sign == "minus" else 1.0
    l2 = np.zeros((4, 3, 3))
    l3 = np.zeros((36, 3, 2))
    for u, (g1, k1) in enumerate(itertools.product(range(2), range(2))):
        f = ex.attack_cost.mean() * cfg.f_modulation[g1][k1]
        for r, c in itertools.product(range(3), range(3)):
            a = alien_pick[r]
            total = sum(dist[i, a] for i in range(n)) + sum(
                dist[explorer_pick[c][j], j] for j in range(m)
            )
            d = total / (n + m) * cfg.distance_scale
            l2[u, r, c] = sign * float(energy_cost_closed(d, f, al.attack_cost[a], n, m, cfg))
            unit = u * 9 + r * 3 + c
            tre = np.mean([tr_e[explorer_pick[c][j]] for j in range(m)])
            for k in range(3):
                keff = (k + 1) * float(area_scale(k + 1, m / n, cfg))
                for col, g in enumerate((m, 1)):
                    l3[unit, k, col] = sign * float(hp_cost_closed(keff, tre, g, tr_a[a], cfg))
    return l2, l3


def test_structure_is_the_full_form_tree() -> None:
    gut = build_explore_gut(CFG)
    assert gut.node_count() == 41 == 1 + 4 + 36
    assert gut.units_per_level == (1, 4, 36)
    assert node_count_formula([(2, 2), (3, 3), (3, 2)]) == 41
    (s,) = load_summaries(EXAMPLE)
    check_tree(gut, explore_features(stack([s]), CFG), 1)


@pytest.mark.parametrize("sign", ["minus", "plus"])
def test_utilities_match_a_per_unit_oracle(sign: str) -> None:
    cfg = NeedsConfig(utility_sign=sign)  # type: ignore[arg-type]
    rng = np.random.default_rng(np.random.SeedSequence(11))
    summaries = [_random_summary(rng, n, m) for n, m in [(1, 1), (5, 3), (3, 7), (10, 2)]]
    sols = build_explore_gut(cfg).solve_all(explore_features(stack(summaries), cfg), 4)
    for b, s in enumerate(summaries):
        l2, l3 = _oracle_units(s, cfg)
        np.testing.assert_allclose(sols[1].payoffs[b], l2, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(sols[2].payoffs[b], l3, rtol=1e-12, atol=1e-12)


def test_example_decision_follows_the_level1_dominance() -> None:
    (s,) = load_summaries(EXAMPLE)
    (d,) = decide_explore(s, CFG)
    assert s.m / s.n > 4 / 9
    assert d.formation == "defend" and d.alien_formation == "attack"
    assert d.tree is not None and d.tree.steps[0].is_pure
    assert len(d.group_targets) == d.groups
    assert d.targets[: d.groups] == d.group_targets
    # the explorer with HP 8 (< 10% of 100) retreats whatever the tree says
    assert dict(zip(d.member_ids, d.member_formations, strict=True))[3] == "retreat"
    assert dict(zip(d.member_ids, d.member_needs, strict=True))[3] == "safety-unmet"


def test_batch_equals_single() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(5))
    summaries = [
        _random_summary(rng, int(rng.integers(1, 8)), int(rng.integers(0, 6))) for _ in range(12)
    ]
    together = decide_explore(summaries, CFG)
    for s, d in zip(summaries, together, strict=True):
        (alone,) = decide_explore([s], CFG)
        assert json.dumps(alone.to_dict()) == json.dumps(d.to_dict())


def test_no_alien_gives_patrol_one_group_without_tree() -> None:
    s = KnowledgeSummary.from_dict(
        {"explorers": [{"id": 1, "x": 0, "y": 0, "hp": 50, "energy": 50}]}
    )
    (d,) = decide_explore(s, CFG)
    assert (d.formation, d.groups, d.tree, d.targets) == ("patrol", 1, None, ())


def test_decision_round_trips_through_json() -> None:
    (s,) = load_summaries(EXAMPLE)
    for rule in ("map", "greedy"):
        (d,) = decide_explore(s, CFG, rule=rule)
        data = json.loads(json.dumps(d.to_dict()))
        assert ExploreDecision.from_dict(data).to_dict() == d.to_dict()
    with pytest.raises(ValueError, match="unknown"):
        ExploreDecision.from_dict({**d.to_dict(), "extra": 1})


def test_full_and_closed_forms_decide_alike() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(8))
    summaries = [_random_summary(rng, 6, 4) for _ in range(5)]
    closed = decide_explore(summaries, CFG)
    full = decide_explore(summaries, NeedsConfig(utility_form="full"))
    for a, b in zip(closed, full, strict=True):
        assert a.tree is not None and b.tree is not None
        assert a.tree.path == b.tree.path
        for sa, sb in zip(a.tree.steps, b.tree.steps, strict=True):
            np.testing.assert_allclose(sa.payoff, sb.payoff, rtol=1e-6)


def test_signs_flip_level3() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(2))
    s = _random_summary(rng, 4, 4)
    (paper,) = decide_explore(s, CFG)
    (authors,) = decide_explore(s, NeedsConfig(utility_sign="plus"))
    # paper: -H, fewer groups and dependent aliens; authors' code: +H, the reverse
    assert (paper.groups, paper.alien_coordination) == (1, "dependent")
    assert (authors.groups, authors.alien_coordination) == (3, "independent")


def test_sample_rule_needs_a_generator_and_is_seeded() -> None:
    (s,) = load_summaries(EXAMPLE)
    a = decide_explore(s, CFG, rule="sample", rng=np.random.default_rng(np.random.SeedSequence(1)))
    b = decide_explore(s, CFG, rule="sample", rng=np.random.default_rng(np.random.SeedSequence(1)))
    assert a[0].to_dict() == b[0].to_dict()
    with pytest.raises(ValueError, match="rng"):
        decide_explore(s, CFG, rule="sample")


@pytest.mark.parametrize(
    "cfg",
    [
        NeedsConfig(),
        NeedsConfig(pooled=True),
        NeedsConfig(w_rule="squash"),
        NeedsConfig(w_rule="clip"),
        NeedsConfig(w_rule="raw", ability_model="energy-hp"),
    ],
)
def test_compiled_level1_matches_the_numpy_reference(cfg: NeedsConfig) -> None:
    from gutree.needs import abilities, level1_matrix

    rng = np.random.default_rng(np.random.SeedSequence(21))
    summaries = [_random_summary(rng, n, m) for n, m in [(1, 1), (10, 1), (6, 2), (9, 4), (3, 8)]]
    batch = stack(summaries)
    ex, al = batch.explorers, batch.aliens
    t_e, r_e = abilities(ex.energy, ex.hp, "explorer", cfg)
    t_a, r_a = abilities(al.energy, al.hp, "alien", cfg)
    m = al.count
    ref = level1_matrix(
        t_e, r_e, ex.mask, (t_a * al.mask).sum(1) / m, (r_a * al.mask).sum(1) / m, m, cfg
    )
    np.testing.assert_allclose(explore_features(batch, cfg).w, ref, rtol=1e-12)


def test_features_reject_a_state_without_alien_or_with_powerless_aliens() -> None:
    s = KnowledgeSummary.from_dict({"explorers": [{"id": 0, "x": 0, "y": 0, "hp": 1, "energy": 1}]})
    with pytest.raises(ValueError, match="summary 0 of the batch has no alien"):
        explore_features(stack([s]), CFG)
    z = KnowledgeSummary.from_dict(
        {
            "explorers": [{"id": 0, "x": 0, "y": 0, "hp": 1, "energy": 1}],
            "aliens": [{"id": 1, "x": 1, "y": 0, "hp": 0, "energy": 0}],
        }
    )
    with pytest.raises(ValueError, match="aliens' average abilities are 0"):
        decide_explore(z, CFG)


def test_group_i_engages_the_ith_ranked_target() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(9))
    s = _random_summary(rng, 3, 2)
    (d,) = decide_explore(s, NeedsConfig(utility_sign="plus"))
    assert d.groups == 3
    assert d.group_targets == (d.targets[0], d.targets[1], d.targets[0])
    assert d.target_ids == tuple(int(s.aliens.ids[i]) for i in d.group_targets)


@pytest.mark.parametrize(
    "cfg",
    [
        NeedsConfig(),
        NeedsConfig(utility_sign="plus", ability_model="energy-hp"),
        NeedsConfig(w_rule="raw", pooled=True),
    ],
)
def test_every_unit_has_a_pure_saddle_point(cfg: NeedsConfig) -> None:
    """W is a product of a row factor and a column factor, E and H are sums of a row term
    and a column term: every unit has a pure saddle point whatever the state
    (docs/landscape.md). Checked on the matrices, independently of the solver."""
    rng = np.random.default_rng(np.random.SeedSequence(31))
    summaries = [
        _random_summary(rng, int(rng.integers(1, 12)), int(rng.integers(1, 12))) for _ in range(40)
    ]
    for sol in build_explore_gut(cfg).solve_all(explore_features(stack(summaries), cfg), 40):
        a = sol.payoffs
        maxmin = a.min(axis=3).max(axis=2)
        minmax = a.max(axis=2).min(axis=2)
        np.testing.assert_allclose(maxmin, minmax, rtol=1e-9, atol=1e-12)


def test_one_batched_tree_call_and_none_for_patrol(monkeypatch: pytest.MonkeyPatch) -> None:
    from gutree.tree import GUT

    calls: list[int] = []
    original = GUT.decide

    def counting(self, states, batch_size=1, rule="map", rng=None):  # type: ignore[no-untyped-def]
        calls.append(batch_size)
        return original(self, states, batch_size, rule, rng)

    monkeypatch.setattr(GUT, "decide", counting)
    rng = np.random.default_rng(np.random.SeedSequence(4))
    summaries = [_random_summary(rng, 1, int(rng.integers(1, 6))) for _ in range(25)]
    lonely = KnowledgeSummary.from_dict(
        {"explorers": [{"id": 0, "x": 0, "y": 0, "hp": 100, "energy": 100}]}
    )
    decisions = decide_explore([*summaries, lonely], CFG)
    assert calls == [25]
    assert decisions[-1].formation == "patrol"
    calls.clear()
    decide_explore([lonely, lonely], CFG)
    assert calls == []


@pytest.mark.parametrize(
    "cfg",
    [NeedsConfig(), NeedsConfig(utility_sign="plus"), NeedsConfig(c0=0.37, b0=1.3)],
)
def test_compiled_levels_2_and_3_are_the_array_expressions_bit_for_bit(cfg: NeedsConfig) -> None:
    """The closed forms' compiled payoffs (gut.payoff_kernel) equal, byte for byte, the
    numpy expressions they replace (written here as they were), on random states."""
    rng = np.random.default_rng(np.random.SeedSequence(31))
    sizes = [(1, 1), (10, 1), (6, 2), (9, 4), (3, 8), (25, 25)]
    f = explore_features(stack([_random_summary(rng, n, m) for n, m in sizes]), cfg)
    gut = build_explore_gut(cfg)
    whom, how = gut.levels[1].utility, gut.levels[2].utility
    p2, p3 = gut.unit_paths(2), gut.unit_paths(3)
    c = cfg
    fmod = np.asarray(c.f_modulation, dtype=np.float64)[p2[:, 0, 0], p2[:, 0, 1]]
    unit_f = f.f0[:, None] * fmod[None, :]
    slope = c.b1 * c.b11 * (f.n - f.m) + c.b3 * c.b13 * f.n / c.speed
    nm = c.b2 * f.n * f.m
    attack = (
        c.b12_explorer * c.phi_alien * unit_f[:, :, None]
        - (c.b12_alien * c.phi_explorer) * f.q[:, None, :]
    )
    e = c.b0 + slope[:, None, None, None] * f.d[:, None] + (nm[:, None, None] * attack)[..., None]
    sign = -1.0 if c.utility_sign == "minus" else 1.0
    assert whom(f, f.batch_size, p2).tobytes() == (sign * e).tobytes()
    tr_m, tr_e = f.tr_m[:, p3[:, 1, 0]], f.tr_e[:, p3[:, 1, 1]]
    ke = sign * c.c1 * c.rho_explorer * c.phi_alien
    ga = sign * c.c1 * c.rho_alien * c.phi_explorer
    h = ((ke * tr_e)[:, :, None] * f.k_eff[:, None, :])[..., None] - (
        (ga * tr_m)[:, :, None] * f.g[:, None, :]
    )[:, :, None, :]
    if c.c0 != 0.0:
        h += sign * c.c0
    got = how(f, f.batch_size, p3)
    assert got.shape == (len(sizes), 36, 3, 2) and got.tobytes() == h.tobytes()

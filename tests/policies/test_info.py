"""Information models: truth, the paper's regressors with seeded noise, clipping."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore.gut.levels import decide_explore
from gutree.domain.explore.gut.summary import AgentTable, KnowledgeSummary
from gutree.policies import CompleteInfo, GutFC, PaperRegressor, make_info_model
from gutree.policies.info import B_ASC, B_UC
from gutree.policies.knowledge import build_summaries
from gutree.policies.learned import team_hp_uc

POS = [[50, 80], [55, 84], [58, 76]]
ALIENS = [[60, 80], [62, 86], [150, 20]]  # the third is not perceived


def _view(make_view):
    hp_uc = np.array([[0.2, 0.0, 0.0], [0.4, 0.0, 0.0], [0.0, 0.3, 0.0]])
    return make_view(
        POS, ALIENS, alien_hp=[60, 80, 100], alien_energy=[70, 90, 100], hp_uc=hp_uc, hp_asc=12.5
    )


def test_team_hp_uc_is_the_mean_of_nonzero_hits() -> None:
    hp_uc = np.array([[0.2, 0.0], [0.4, 0.0], [0.0, 0.3]])
    members = np.array([[True, True, True], [False, False, True], [True, False, False]])
    got = team_hp_uc(hp_uc, members)
    np.testing.assert_allclose(got, [[0.3, 0.3], [0.0, 0.3], [0.2, 0.0]])


def test_complete_is_the_truth_within_perception(make_view) -> None:
    view = _view(make_view)
    members = np.ones((1, 3), bool)
    known = view.alien_alive[None, :]
    (s,) = build_summaries(view, members, known, CompleteInfo(), np.random.default_rng(0))
    assert s.aliens.ids.tolist() == [0, 1]
    np.testing.assert_array_equal(s.aliens.energy, [70, 90])
    np.testing.assert_array_equal(s.aliens.attack_cost, [0.03, 0.03])


@pytest.mark.parametrize("kind", ["linear", "poly"])
def test_regressor_reproduces_the_papers_formula(make_view, kind: str) -> None:
    view = _view(make_view)
    members = np.array([[True, True, True], [False, False, True]])
    known = np.repeat(view.alien_alive[None, :], 2, axis=0)
    model = make_info_model(kind)
    summaries = build_summaries(view, members, known, model, np.random.default_rng(7))
    eps = np.random.default_rng(7).standard_normal((2, 2, 3))
    x = np.array([[0.3, 0.3, 0.0], [0.0, 0.3, 0.0]])  # each decider's pooled HP_uc
    a = 12.5
    if kind == "linear":
        uc = x * B_UC[0] + eps[0]
        el = 100 - a * B_ASC[0] + eps[1]
    else:
        uc = x**2 * B_UC[2] + x * B_UC[1] + eps[0]
        el = 100 - a**2 * B_ASC[2] - a * B_ASC[1] + eps[1]
    for b, s in enumerate(summaries):
        np.testing.assert_allclose(s.aliens.attack_cost, np.clip(uc[b, :2], 0, 100), rtol=1e-12)
        np.testing.assert_allclose(s.aliens.energy, np.clip(el[b, :2], 0, 100), rtol=1e-12)
        # positions and HP are observed, not estimated
        np.testing.assert_array_equal(s.aliens.hp, [60, 80])


def test_unobserved_alien_gets_the_formula_at_zero_clipped() -> None:
    from gutree.domain.explore import ExploreConfig

    model = PaperRegressor("linear")
    model.reset(ExploreConfig(), np.random.default_rng(0))
    rng_a, rng_b = np.random.default_rng(3), np.random.default_rng(3)

    class V:  # the two fields estimate() reads
        n_aliens = 4
        hp_asc = 5000.0

    est = model.estimate(V(), np.zeros((2, 4)), rng_a)  # type: ignore[arg-type]
    eps = rng_b.standard_normal((2, 2, 4))
    np.testing.assert_allclose(est.attack_cost, np.clip(eps[0], 0, 100))
    assert np.all(est.energy == 0.0)  # 100 - 5000 * 0.03 < 0, clipped
    assert np.all(est.attack_cost >= 0)


def test_incomplete_information_changes_the_decision_inputs_exactly(make_view) -> None:
    """GUT (FC) with ``linear`` decides exactly as the tree on the formula's summary."""
    view = _view(make_view)
    pol = GutFC(info=make_info_model("linear"))
    orders = pol.decide(view, np.random.default_rng(11))
    eps = np.random.default_rng(11).standard_normal((2, 1, 3))
    ids = np.flatnonzero(view.alive)
    known = np.flatnonzero(view.alien_alive)
    hp_uc = np.array([0.3, 0.3, 0.0])
    summary = KnowledgeSummary(
        AgentTable.build(
            "explorers", ids, view.positions, view.hp, view.energy, view.unit_attack_cost
        ),
        AgentTable.build(
            "aliens",
            known,
            view.alien_positions[known],
            view.alien_hp[known],
            np.clip(100 - 12.5 * 0.03 + eps[1, 0, known], 0, 100),
            np.clip(hp_uc[known] * 0.08 + eps[0, 0, known], 0, 100),
        ),
    )
    (d,) = decide_explore([summary], pol.needs_config)
    assert orders.formation[0] == {"attack": 1, "defend": 2}[d.formation]
    assert sorted(set(orders.target.tolist())) == sorted(set(d.target_ids))


def test_regressor_validates() -> None:
    with pytest.raises(ValueError, match=r"PaperRegressor\.kind"):
        PaperRegressor("cubic")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="noise_std"):
        PaperRegressor(noise_std=-1.0)

"""The learned predictor: revelation within the inspection range, error falls with data."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig
from gutree.policies import LearnedRegressor, PaperRegressor
from gutree.policies.learned import OnlineRidge, revealed_aliens


def _true_energy(hp_asc: float) -> float:
    return 100.0 - 0.5 * hp_asc  # a world unlike the paper's prior (slope -0.03)


def _sample_view(make_view, rng: np.random.Generator):
    hp_asc = float(rng.uniform(0, 60))
    # alien 0 within inspection range (8 units), alien 1 perceived but 14 units away
    hp_uc = np.zeros((1, 2))
    hp_uc[0, 0] = rng.uniform(0.05, 0.4)
    return make_view(
        [[50, 80]],
        [[58, 80], [64, 80]],
        alien_energy=[_true_energy(hp_asc), 50],
        hp_uc=hp_uc,
        hp_asc=hp_asc,
    )


def _error(model: LearnedRegressor, make_view, rng: np.random.Generator) -> float:
    errs = []
    for a in (5.0, 20.0, 40.0, 55.0):
        view = make_view([[50, 80]], [[58, 80], [64, 80]], hp_asc=a)
        est = model.estimate(view, np.array([[0.0, 0.2], [0.3, 0.1]]), rng)
        errs.append(np.abs(est.energy - _true_energy(a)).mean())
        errs.append(np.abs(est.attack_cost - 0.03).mean())
    return float(np.mean(errs))


def test_only_aliens_within_the_inspection_range_are_revealed(make_view) -> None:
    view = make_view([[50, 80]], [[58, 80], [64, 80], [200, 10]])
    assert revealed_aliens(view, 10.0).tolist() == [0]
    assert revealed_aliens(view, 15.0).tolist() == [0, 1]


def test_prior_until_min_samples_is_the_linear_regressor(make_view) -> None:
    model = LearnedRegressor(min_samples=5)
    model.reset(ExploreConfig(), np.random.default_rng(0))
    view = make_view([[50, 80]], [[58, 80]], hp_asc=10.0, hp_uc=[[0.2]])
    prior = PaperRegressor("linear")
    prior.reset(ExploreConfig(), np.random.default_rng(0))
    a = model.estimate(view, np.array([[0.2]]), np.random.default_rng(4))
    b = prior.estimate(view, np.array([[0.2]]), np.random.default_rng(4))
    np.testing.assert_array_equal(a.attack_cost, b.attack_cost)
    np.testing.assert_array_equal(a.energy, b.energy)


def test_error_falls_as_revealed_samples_accumulate(make_view) -> None:
    model = LearnedRegressor(min_samples=10)
    model.reset(ExploreConfig(), np.random.default_rng(0))
    data_rng, eval_rng = np.random.default_rng(1), np.random.default_rng(2)
    errors = {}
    seen = 0
    for checkpoint in (0, 12, 200):
        while seen < checkpoint:
            model.observe(_sample_view(make_view, data_rng))
            seen += 1
        errors[checkpoint] = _error(model, make_view, eval_rng)
    assert model.uc.count == 200 and model.el.count == 200  # one sample a decision
    assert errors[12] < errors[0]
    assert errors[200] <= errors[12] + 1e-9
    assert errors[200] < 0.05 * errors[0]


def test_reset_forgets(make_view) -> None:
    model = LearnedRegressor()
    model.reset(ExploreConfig(), np.random.default_rng(0))
    model.observe(_sample_view(make_view, np.random.default_rng(0)))
    assert model.uc.count == 1
    model.reset(ExploreConfig(), np.random.default_rng(0))
    assert model.uc.count == 0 and model.el.count == 0


def test_online_ridge_matches_batch_least_squares() -> None:
    rng = np.random.default_rng(5)
    s = rng.uniform(0, 1, 50)
    y = 2.0 - 3.0 * s + 0.5 * s * s + rng.normal(0, 0.01, 50)
    r = OnlineRidge((0.0, 0.0, 0.0), ridge=1e-9)
    r.update(s[:20], y[:20])
    r.update(s[20:], y[20:])
    x = np.stack([np.ones_like(s), s, s * s], axis=1)
    ref, *_ = np.linalg.lstsq(x, y, rcond=None)
    np.testing.assert_allclose(r.coefficients(), ref, rtol=1e-5, atol=1e-6)


def test_learned_validates() -> None:
    with pytest.raises(ValueError, match="inspection_range"):
        LearnedRegressor(inspection_range=-1.0)
    with pytest.raises(ValueError, match="min_samples"):
        LearnedRegressor(min_samples=0)

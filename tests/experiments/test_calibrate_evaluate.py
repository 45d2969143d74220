"""Candidate worlds on the reference cell: common seeds, workers, the fit, a real trial."""

from __future__ import annotations

from gutree.experiments.calibration.evaluate import POLICIES, candidate_specs
from gutree.experiments.calibration.fit import evaluate_scales, fit_scales
from gutree.experiments.calibration.scales import FITTED_WORLDS, default_scales
from helpers.fake_trial import fake_trial_record

TODAY = default_scales()
OTHER = {
    "step_length": 0.1,
    "attack_period": 4,
    "disengage_fraction": 0.3,
    "alien_reaction_range": 20.0,
    "alien_leash": 7.0,
}


def test_every_candidate_gets_the_same_seeds() -> None:
    a, b = candidate_specs(TODAY, 3, seed=5), candidate_specs(OTHER, 3, seed=5)
    assert [s.seed for s in a] == [s.seed for s in b]
    assert [s.policy for s in a] == [p for p in POLICIES for _ in range(3)]
    assert dict(b[0].overrides)["step_length"] == 0.1
    assert dict(a[0].overrides)["step_length"] == TODAY["step_length"]
    assert len({s.seed for s in a}) == 9  # distinct across trials and policies
    assert [s.seed for s in candidate_specs(TODAY, 3, seed=6)] != [s.seed for s in a]


def test_one_or_two_workers_give_the_same_fit() -> None:
    one = fit_scales(trials=3, seed=1, budget=4, workers=1, trial_fn=fake_trial_record)
    two = fit_scales(trials=3, seed=1, budget=4, workers=2, trial_fn=fake_trial_record)
    assert one == two
    assert one.mode == "fit" and len(one.evaluations) == 4
    assert one.table.value(one.objective) == min(e.objective for e in one.evaluations)


def test_evaluate_is_the_fit_tables_candidate() -> None:
    fit = fit_scales(trials=2, seed=3, budget=1, trial_fn=fake_trial_record)
    only = evaluate_scales(TODAY, trials=2, seed=3, trial_fn=fake_trial_record)
    assert only.scales == fit.scales == TODAY
    assert only.readings == {}  # an evaluation plays the world's own (frozen) readings
    v1 = FITTED_WORLDS["explore_v1"]  # no readings to pick: the fit's table is the candidate's
    fit1 = fit_scales(trials=2, seed=3, budget=1, trial_fn=fake_trial_record, world=v1)
    only1 = evaluate_scales(default_scales(v1.scales), trials=2, seed=3,
                            trial_fn=fake_trial_record, world=v1)  # fmt: skip
    assert only1.table == fit1.table and only1.scales == fit1.scales
    # the fake records carry order counts: all 6 statistics of each policy
    assert only.table.terms == 18


def test_real_trials_fill_the_fit_table() -> None:
    result = evaluate_scales(TODAY, trials=1, seed=0)
    assert len(result.table.rows) == 18
    assert all(r.ours is not None and r.ours.n == 1 for r in result.table.rows[:5])
    assert result.table.terms in (15, 18)  # 18 once the records carry attack/defend orders


def test_the_decision_model_meets_the_same_trials() -> None:
    from gutree.experiments.calibration.evaluate import candidate_specs
    from gutree.experiments.calibration.scales import FREE_SCALES

    values = {s.name: s.default for s in FREE_SCALES}
    paper = candidate_specs(values, 2, 5)
    authors = candidate_specs(values, 2, 5, decision_model="authors-code")
    assert [s.seed for s in paper] == [s.seed for s in authors]  # common random numbers
    assert {s.decision_model for s in paper} == {"paper"}
    assert {s.decision_model for s in authors} == {"authors-code"}

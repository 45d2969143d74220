"""The optimiser on a cheap fake objective: budget, determinism, integers, the best point."""

from __future__ import annotations

from gutree.experiments.calibration.optimise import Evaluation, optimise
from gutree.experiments.calibration.scales import V0_SCALES, FreeScale, Scales


def bowl(values: Scales) -> float:
    """A smooth fake objective, smallest at map_scale 0.9, step 0.1, period 12."""
    return (
        ((values["map_scale"] - 0.9) / 0.1) ** 2
        + ((values["step_length"] - 0.1) / 0.01) ** 2
        + (values["attack_period"] - 12) ** 2 / 4
    )


def test_a_tiny_budget_is_deterministic_and_respected() -> None:
    seen: list[Evaluation] = []
    first = optimise(V0_SCALES, bowl, budget=9, on_evaluation=seen.append)
    second = optimise(V0_SCALES, bowl, budget=9)
    assert first == second
    assert len(first.evaluations) == 9 and list(first.evaluations) == seen
    assert [e.index for e in first.evaluations] == list(range(1, 10))
    # the screen: every attack period of the grid at the defaults, today's first
    screen = [e.values for e in first.evaluations if e.stage == "screen"]
    assert [v["attack_period"] for v in screen] == [8, 4, 6, 12, 16]
    assert all((v["map_scale"], v["step_length"]) == (0.7, 0.075) for v in screen)
    assert first.best.objective == min(e.objective for e in first.evaluations)
    assert first.best.objective < bowl(
        {"map_scale": 0.7, "step_length": 0.075, "attack_period": 12}
    )


def test_points_stay_in_bounds_and_distinct() -> None:
    outcome = optimise(V0_SCALES, bowl, budget=40)
    points = [e.scales for e in outcome.evaluations]
    assert len(set(points)) == len(points)
    for e in outcome.evaluations:
        v = e.values
        assert 0.5 <= v["map_scale"] <= 1.5 and 0.03 <= v["step_length"] <= 0.2
        assert isinstance(v["attack_period"], int) and v["attack_period"] in (4, 6, 8, 12, 16)


def test_a_larger_budget_finds_the_bowls_bottom() -> None:
    best = optimise(V0_SCALES, bowl, budget=80).best.values
    assert best["attack_period"] == 12
    assert abs(best["map_scale"] - 0.9) < 0.03 and abs(best["step_length"] - 0.1) < 0.003


def test_a_budget_of_one_evaluates_todays_world_only() -> None:
    outcome = optimise(V0_SCALES, bowl, budget=1)
    assert [e.values for e in outcome.evaluations] == [
        {"map_scale": 0.7, "step_length": 0.075, "attack_period": 8}
    ]


def test_integer_scales_alone_are_a_grid_search() -> None:
    period = FreeScale("attack_period", 2, 24, 8, integer=True, grid=(4, 8, 12))
    outcome = optimise([period], lambda v: abs(v["attack_period"] - 11), budget=10)
    assert len(outcome.evaluations) == 3 and outcome.best.values == {"attack_period": 12}

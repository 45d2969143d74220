"""Decision records: explain() text, to_dict() JSON round trip, from_dict validation."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from gutree.tree import Decision, LevelStep


@pytest.mark.parametrize("rule", ["map", "greedy", "sample"])
def test_to_dict_round_trips_through_json(kit, rule: str) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=21, shapes=[(2, 2), (3, 3), (3, 2)])
    rng = np.random.default_rng(0) if rule == "sample" else None
    d = gut.decide(np.array([0.5]), 1, rule, rng)[0]
    data = d.to_dict()
    text = json.dumps(data)
    back = Decision.from_dict(json.loads(text))
    assert back.to_dict() == data
    assert back.path == d.path
    assert back.choices == d.choices
    assert back.explain() == d.explain()
    for s_back, s in zip(back.steps, d.steps, strict=True):
        np.testing.assert_array_equal(s_back.payoff, s.payoff)
        assert s_back.probability == s.probability


def test_decision_fields_are_consistent(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=22, shapes=[(2, 2), (3, 3)])
    d = gut.decide_one(np.zeros(1))
    assert len(d.steps) == 2
    assert d.joint_probability == pytest.approx(np.prod([s.probability for s in d.steps]))
    for s in d.steps:
        np.testing.assert_allclose(s.situation_probs, np.outer(s.row_strategy, s.col_strategy))
        assert s.value == pytest.approx(float(s.row_strategy @ s.payoff @ s.col_strategy), abs=1e-9)
        assert s.max_marginals is not None
        assert s.max_marginals.max() == pytest.approx(d.map_probability)
    assert d.values == tuple(s.value for s in d.steps)
    assert d.row_choices == tuple(s.row_labels[s.row] for s in d.steps)
    assert d.rows == tuple(r for r, _ in d.path)


def test_explain_shows_matrices_equilibria_and_probabilities(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=23, shapes=[(2, 2), (2, 3)], mixed_bias=1.0)
    d = gut.decide_one(np.zeros(1))
    text = d.explain()
    lines = text.splitlines()
    assert lines[0] == "GUT decision: " + " / ".join(d.row_choices)
    assert f"joint probability of the chosen path: {d.joint_probability:.6g}" in text
    assert "MAP probability (tau)" in text
    for n, s in enumerate(d.steps, start=1):
        assert f"Level {n} '{s.level}' (unit {s.unit}): chose {s.row_choice!r}" in text
        assert f"value {s.value + 0.0:.6g}" in text
    assert "equilibrium (mixed)" in text
    assert text.count("situation probabilities x_g * y_k:") == 2
    assert text.count("max-marginals") == 2
    greedy = gut.decide_one(np.zeros(1), "greedy").explain()
    assert "Algorithm 1" in greedy
    assert "max-marginals" not in greedy


def test_from_dict_rejects_unknown_and_missing_keys(kit) -> None:  # type: ignore[no-untyped-def]
    d = kit.make_gut(seed=24, shapes=[(2, 2), (2, 2)]).decide_one(None).to_dict()
    with pytest.raises(ValueError, match=re.escape("Decision.from_dict: unknown key(s) ['extra']")):
        Decision.from_dict({**d, "extra": 1})
    step = dict(d["steps"][0])
    del step["payoff"]
    with pytest.raises(
        ValueError, match=re.escape("LevelStep.from_dict: missing key(s) ['payoff']")
    ):
        LevelStep.from_dict(step)


def test_from_dict_rejects_inconsistent_steps(kit) -> None:  # type: ignore[no-untyped-def]
    d = kit.make_gut(seed=25, shapes=[(2, 3), (2, 2)]).decide_one(None).to_dict()
    step = d["steps"][0]
    with pytest.raises(
        ValueError, match=re.escape("LevelStep.from_dict: row must be in [0, 1], got 2")
    ):
        LevelStep.from_dict({**step, "row": 2})
    with pytest.raises(
        ValueError,
        match=re.escape("LevelStep.from_dict: payoff must have shape (2, 3), got (3, 2)"),
    ):
        LevelStep.from_dict({**step, "payoff": np.zeros((3, 2)).tolist()})
    with pytest.raises(
        ValueError, match=re.escape("LevelStep.from_dict: col_strategy must have length 3")
    ):
        LevelStep.from_dict({**step, "col_strategy": [1.0]})

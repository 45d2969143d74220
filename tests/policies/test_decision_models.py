"""``decision_model`` of the explorer policies: ``paper`` (default) and ``authors-code``
(docs/policies.md, "Decision models")."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, run_trial
from gutree.domain.explore.codes import ATTACK, DEFEND
from gutree.policies import make_alien_policy, make_explorer_policy

GUT_POLICIES = ("gut-nc", "gut-pc", "gut-fc")
CLASSES = {"gut-nc": "GutNC", "gut-pc": "GutPC", "gut-fc": "GutFC", "qmix-greedy": "QmixGreedy"}
#: explore_v1: at this size and seed explore_v2's gut-fc trial happens to be the same under
#: both decision models, so the test would not see the model at work.
SMALL = ExploreConfig.explore_v1(n_explorers=6, n_aliens=6)


@pytest.mark.parametrize("name", [*GUT_POLICIES, "qmix-greedy"])
def test_the_field_defaults_to_paper_and_is_validated(name: str) -> None:
    assert make_explorer_policy(name).decision_model == "paper"  # type: ignore[attr-defined]
    policy = make_explorer_policy(name, decision_model="authors-code")
    assert policy.decision_model == "authors-code"  # type: ignore[attr-defined]
    msg = f"{CLASSES[name]}.decision_model: must be one of ('paper', 'authors-code'), got 'x'"
    with pytest.raises(ValueError) as err:
        make_explorer_policy(name, decision_model="x")
    assert str(err.value) == msg


@pytest.mark.parametrize("name", GUT_POLICIES)
def test_gut_policies_follow_their_model(name: str, make_view: Callable[..., object]) -> None:
    # 4 explorers in one sensing cluster, 1 alien: m/n = 1/4, in the band (1/5, 1/3] where
    # the paper's reading defends and the authors' code attacks
    view = make_view([[0, 0], [2, 0], [0, 2], [2, 2]], [[8, 1]])
    rng = np.random.default_rng(np.random.SeedSequence(1))
    formations = {}
    for model in ("paper", "authors-code"):
        policy = make_explorer_policy(name, decision_model=model)
        formations[model] = policy.decide(view, rng).formation.tolist()  # type: ignore[arg-type]
    assert formations == {"paper": [DEFEND] * 4, "authors-code": [ATTACK] * 4}


@pytest.mark.parametrize("name", [*GUT_POLICIES, "qmix-greedy"])
def test_authors_code_trials_are_deterministic(name: str) -> None:
    def record(model: str, seed: int) -> dict[str, object]:
        policy = make_explorer_policy(name, decision_model=model)
        return run_trial(SMALL, policy, make_alien_policy("self"), seed).to_record()

    twins = [record("authors-code", 3) for _ in range(2)]
    assert twins[0] == twins[1]
    paper = record("paper", 3)
    if name == "qmix-greedy":  # no matrix game, no descent: the model changes nothing
        assert twins[0] == paper
    else:
        assert twins[0] != paper

"""Registries: every CLI name builds a real object; unknown names list the allowed ones."""

from __future__ import annotations

import pytest

from gutree.domain.explore import AlienPolicy, ExplorerPolicy, SelfInterestedAliens
from gutree.needs import NeedsConfig
from gutree.policies import (
    ALIEN_POLICIES,
    EXPLORER_POLICIES,
    INFO_MODELS,
    InfoModel,
    QmixGreedyAliens,
    make_alien_policy,
    make_explorer_policy,
    make_info_model,
    register_alien_policy,
    register_explorer_policy,
    unregister_policy,
)
from gutree.policies.base import PolicyBase


def test_the_papers_names_come_first() -> None:
    assert tuple(EXPLORER_POLICIES)[:4] == ("gut-nc", "qmix-greedy", "gut-pc", "gut-fc")
    assert tuple(ALIEN_POLICIES)[:2] == ("self", "qmix-greedy")
    assert tuple(INFO_MODELS) == ("complete", "linear", "poly", "learned")


def test_a_policy_registered_in_a_conftest_is_in_the_registry(test_policy: str) -> None:
    assert test_policy in EXPLORER_POLICIES
    assert make_explorer_policy(test_policy).name == test_policy


@pytest.mark.parametrize("name", list(EXPLORER_POLICIES))
@pytest.mark.parametrize("info", list(INFO_MODELS))
def test_explorer_policy_by_name(name: str, info: str) -> None:
    pol = make_explorer_policy(name, info, needs_config=NeedsConfig(w_rule="clip"))
    assert isinstance(pol, ExplorerPolicy)
    assert pol.name == name
    if not isinstance(pol, PolicyBase):  # a baseline: takes and ignores info, needs_config
        return
    assert pol.info.name == info
    assert pol.needs_config.w_rule == "clip"
    # a fresh information model per policy (the learned one holds per-trial state)
    other = make_explorer_policy(name, info)
    assert isinstance(other, PolicyBase) and other.info is not pol.info


def test_alien_policies_by_name() -> None:
    selfish = make_alien_policy("self")
    assert type(selfish) is SelfInterestedAliens  # reused from the simulator, not duplicated
    assert isinstance(make_alien_policy("qmix-greedy"), QmixGreedyAliens)
    for name in ALIEN_POLICIES:
        pol = make_alien_policy(name)
        assert isinstance(pol, AlienPolicy) and pol.name == name


@pytest.mark.parametrize("name", list(INFO_MODELS))
def test_info_models_by_name(name: str) -> None:
    model = make_info_model(name)
    assert isinstance(model, InfoModel) and model.name == name


@pytest.mark.parametrize(
    ("call", "allowed"),
    [
        (lambda: make_explorer_policy("gut-xx"), ", ".join(EXPLORER_POLICIES)),
        (lambda: make_alien_policy("greedy"), ", ".join(ALIEN_POLICIES)),
        (lambda: make_info_model("quadratic"), "complete, linear, poly, learned"),
        (lambda: make_explorer_policy("gut-fc", info="bogus"), "complete, linear, poly, learned"),
    ],
)
def test_unknown_names_list_the_allowed_ones(call, allowed: str) -> None:
    with pytest.raises(ValueError, match=f"allowed: {allowed}$"):
        call()


def test_bad_options_are_value_errors() -> None:
    with pytest.raises(ValueError, match="bad option"):
        make_explorer_policy("gut-nc", graph="range")
    with pytest.raises(ValueError, match=r"GutFC\.graph"):
        make_explorer_policy("gut-fc", graph="ring")
    with pytest.raises(ValueError, match="rule"):
        make_explorer_policy("gut-pc", rule="best")
    with pytest.raises(ValueError, match="attack_threshold"):
        make_explorer_policy("qmix-greedy", attack_threshold=-1.0)
    with pytest.raises(ValueError, match="bad option"):
        make_info_model("learned", radius=3.0)
    pol = make_explorer_policy("gut-fc", info="learned", info_options={"min_samples": 3})
    assert pol.info.min_samples == 3  # type: ignore[attr-defined]


def test_register_and_unregister_an_alien_policy() -> None:
    register_alien_policy("all-dependent", lambda: SelfInterestedAliens(dependent_prob=1.0))
    try:
        assert "all-dependent" in ALIEN_POLICIES
        pol = make_alien_policy("all-dependent")
        assert isinstance(pol, SelfInterestedAliens) and pol.dependent_prob == 1.0
    finally:
        unregister_policy("all-dependent", side="aliens")
    assert "all-dependent" not in ALIEN_POLICIES


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: register_explorer_policy("Bad Name", SelfInterestedAliens),
         "explorer policy name: must be lower-case words joined by '-' (like 'gut-fc'), "
         "got 'Bad Name'"),
        (lambda: register_explorer_policy("gut-fc", SelfInterestedAliens),
         "explorer policy 'gut-fc': already registered (pass replace=True)"),
        (lambda: register_alien_policy("fine", 3), "alien policy 'fine': factory must be "
         "callable, got 3"),
        (lambda: unregister_policy("gut-xx"), "explorers policy 'gut-xx': not registered"),
        (lambda: unregister_policy("self", side="both"),
         "side: must be 'explorers' or 'aliens', got 'both'"),
    ],
)  # fmt: skip
def test_registration_errors_name_the_problem(call, message: str) -> None:
    with pytest.raises(ValueError) as err:
        call()
    assert str(err.value) == message

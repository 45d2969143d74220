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
)


def test_names_are_the_issues() -> None:
    assert tuple(EXPLORER_POLICIES) == ("gut-nc", "qmix-greedy", "gut-pc", "gut-fc")
    assert tuple(ALIEN_POLICIES) == ("self", "qmix-greedy")
    assert tuple(INFO_MODELS) == ("complete", "linear", "poly", "learned")


@pytest.mark.parametrize("name", list(EXPLORER_POLICIES))
@pytest.mark.parametrize("info", list(INFO_MODELS))
def test_explorer_policy_by_name(name: str, info: str) -> None:
    pol = make_explorer_policy(name, info, needs_config=NeedsConfig(w_rule="clip"))
    assert isinstance(pol, ExplorerPolicy)
    assert pol.name == name
    assert pol.info.name == info  # type: ignore[attr-defined]
    assert pol.needs_config.w_rule == "clip"  # type: ignore[attr-defined]
    # a fresh information model per policy (the learned one holds per-trial state)
    other = make_explorer_policy(name, info)
    assert other.info is not pol.info  # type: ignore[attr-defined]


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
        (lambda: make_explorer_policy("gut-xx"), "gut-nc, qmix-greedy, gut-pc, gut-fc"),
        (lambda: make_alien_policy("greedy"), "self, qmix-greedy"),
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

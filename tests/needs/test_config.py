"""NeedsConfig: defaults from docs/reference.md, from_dict, validation messages."""

from __future__ import annotations

import json

import pytest

from gutree.errors import ConfigError
from gutree.needs import NeedsConfig


def test_defaults_are_the_reference_values() -> None:
    c = NeedsConfig()
    assert (c.explorer_gamma, c.explorer_delta, c.alien_gamma, c.alien_delta) == (
        0.0111,
        0.0222,
        0.0107,
        0.0143,
    )
    assert c.a1 == 0.3 and c.w_bands[1][1:] == (0.3, 0.5, 1.0, 0.8)
    assert (c.b11, c.b12_explorer, c.b12_alien, c.b13) == (3.0, 1.0, 3.0, 5.0)
    assert (c.rho_explorer, c.rho_alien) == (3.0, 1.0)
    assert c.utility_sign == "minus" and c.ability_model == "energy"


def test_round_trip_through_json() -> None:
    c = NeedsConfig(utility_sign="plus", ability_model="energy-hp", speed=5.0)
    again = NeedsConfig.from_dict(json.loads(json.dumps(c.to_dict())))
    assert again == c


def test_unknown_key_is_rejected_with_its_name() -> None:
    with pytest.raises(ConfigError, match=r"unknown key\(s\) \['gama'\]"):
        NeedsConfig.from_dict({"gama": 1.0})


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"utility_sign": "both"}, r"NeedsConfig.utility_sign: must be one of"),
        ({"ability_model": "hp"}, r"NeedsConfig.ability_model: must be one of"),
        ({"w_rule": "x1000"}, r"NeedsConfig.w_rule: must be one of"),
        ({"speed": 0.0}, r"NeedsConfig.speed: must be > 0, got 0.0"),
        ({"b11": -1.0}, r"NeedsConfig.b11: must be >= 0, got -1.0"),
        ({"safety_threshold": 1.5}, r"NeedsConfig.safety_threshold: must be in \[0, 1\]"),
        ({"poisson_tol": 0.1}, r"NeedsConfig.poisson_tol: must be in \(0, 1e-3\)"),
        ({"a1": float("nan")}, r"NeedsConfig.a1: must be a finite number"),
        ({"w_bands": ((1.0, 1, 1, 1, 1),)}, r"the last band must be open"),
        ({"pooled": 1}, r"NeedsConfig.pooled: must be a bool"),
    ],
)
def test_bad_values_name_the_field(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        NeedsConfig(**kwargs)  # type: ignore[arg-type]


def test_the_sign_has_value_names_of_its_own() -> None:
    """``utility_sign`` no longer reuses the decision models' names ``paper`` and
    ``authors-code``; the old values are still read, and say what they are now."""
    from gutree.domain.explore.gut.models import DECISION_MODELS

    assert NeedsConfig().utility_sign == "minus"
    assert not {"minus", "plus"} & set(DECISION_MODELS)
    for old, new in (("paper", "minus"), ("authors-code", "plus")):
        with pytest.warns(DeprecationWarning, match=f"utility_sign '{old}' is now '{new}'"):
            assert NeedsConfig.from_dict({"utility_sign": old}).utility_sign == new

"""ExploreConfig validation: unknown keys and out-of-range values name the field."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig
from gutree.errors import ConfigError


def test_defaults_are_valid_and_round_trip() -> None:
    cfg = ExploreConfig()
    assert ExploreConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.communication_range > cfg.explorer_sensing_range


def test_paper_costs_are_the_defaults() -> None:
    cfg = ExploreConfig()
    assert (cfg.explorer_move_cost, cfg.communication_cost, cfg.explorer_attack_cost) == (
        0.015, 0.006, 0.01,
    )  # fmt: skip
    assert (cfg.alien_attack_cost, cfg.explorer_hp_per_hit, cfg.alien_hp_per_hit) == (
        0.03, 0.15, 0.05,
    )  # fmt: skip


def test_unknown_key_is_an_error() -> None:
    with pytest.raises(ConfigError, match=r"unknown key\(s\) \['sensing'\]"):
        ExploreConfig.from_dict({"sensing": 3.0})


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        (
            "explorer_sensing_range",
            -1,
            r"ExploreConfig.explorer_sensing_range: must be > 0, got -1",
        ),
        ("n_explorers", 0, r"ExploreConfig.n_explorers: must be an integer in \[1, 5000\], got 0"),
        ("n_explorers", 5001, r"ExploreConfig.n_explorers: must be an integer in \[1, 5000\]"),
        ("n_aliens", 2.5, r"ExploreConfig.n_aliens: must be an integer in \[1, 5000\], got 2.5"),
        ("explorer_move_cost", -0.1, r"explorer_move_cost: must be >= 0, got -0.1"),
        ("step_length", float("nan"), r"step_length: must be finite, got nan"),
        ("communication_range", 10.0, r"communication_range: must be > explorer_sensing_range"),
        ("attack_period", 0, r"attack_period: must be >= 1, got 0"),
        ("treasure_x", 1000.0, r"treasure_x: must be in \[0, map_width = 330.0\]"),
        ("n_mountains", 3, r"n_mountains: must be 0, 1 or 2"),
        ("mountain_position", 1.0, r"mountain_position: must be in \(0, 1\)"),
        ("min_defence_fraction", 0.0, r"min_defence_fraction: must be in \(0, 1\]"),
    ],
)
def test_out_of_range_values_name_the_field(key: str, value: object, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        ExploreConfig.from_dict({key: value})


def test_bool_is_not_an_integer() -> None:
    with pytest.raises(ConfigError, match="n_explorers: must be an integer"):
        ExploreConfig.from_dict({"n_explorers": True})


def test_config_is_frozen() -> None:
    cfg = ExploreConfig()
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.n_explorers = 3  # type: ignore[misc]


@pytest.mark.parametrize("fraction", [0.3, 0.5, 0.7])
def test_mountains_stand_at_the_configured_fraction_of_the_route(fraction: float) -> None:
    from gutree.domain.explore.sim.mountains import mountain_centres

    cfg = ExploreConfig.from_dict({"n_mountains": 2, "mountain_position": fraction})
    centres = mountain_centres(cfg)
    pass_centre = centres.mean(axis=0)  # the pass lies between the two mountains
    start = np.array([cfg.start_x, cfg.start_y])
    treasure = np.array([cfg.treasure_x, cfg.treasure_y])
    np.testing.assert_allclose(pass_centre, start + fraction * (treasure - start))
    gap = np.hypot(*(centres[0] - centres[1])) - 2 * cfg.mountain_radius
    assert gap == pytest.approx(cfg.mountain_gap)

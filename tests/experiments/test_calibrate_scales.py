"""The declared table of free scales and its round trip into ExploreConfig."""

from __future__ import annotations

import dataclasses

import pytest

from gutree.domain.explore import ExploreConfig
from gutree.errors import ConfigError
from gutree.experiments.calibration.scales import (
    FREE_SCALES,
    LAYOUT,
    V0_SCALES,
    FreeScale,
    config_for,
    default_scales,
    fitted_world,
    overrides_for,
    parse_scales,
)

FIELDS = {f.name for f in dataclasses.fields(ExploreConfig)}


def test_the_defaults_are_todays_world_exactly() -> None:
    assert config_for(default_scales()) == ExploreConfig()  # the default world, explore_v2
    assert fitted_world("explore_v2").scales == FREE_SCALES
    v1 = fitted_world("explore_v1")
    assert config_for(default_scales(v1.scales), v1.base(), v1.scales) == ExploreConfig.explore_v1()
    v0 = fitted_world("explore_v0")
    assert config_for(default_scales(V0_SCALES), v0.base(), V0_SCALES) == ExploreConfig.explore_v0()
    assert default_scales(V0_SCALES) == {"map_scale": 0.7, "step_length": 0.075, "attack_period": 8}


def test_every_scale_sets_real_config_fields() -> None:
    for scale in (*V0_SCALES, *FREE_SCALES):
        assert scale.fields and set(scale.fields) <= FIELDS, scale.name
    assert V0_SCALES[0].fields == tuple(LAYOUT)


def test_a_candidate_round_trips_through_the_config() -> None:
    values = {"map_scale": 1.0, "step_length": 0.1, "attack_period": 12}
    cfg = config_for(values, ExploreConfig.explore_v0(), V0_SCALES)
    assert (cfg.map_width, cfg.map_height, cfg.start_x, cfg.treasure_x) == (
        240.0,
        160.0,
        20.0,
        220.0,
    )
    assert (cfg.step_length, cfg.attack_period) == (0.1, 12)
    assert ExploreConfig.from_dict(cfg.to_dict()) == cfg
    fields = overrides_for(values, V0_SCALES)
    assert {k: getattr(cfg, k) for k in fields} == fields
    # nothing else moves
    untouched = FIELDS - set(fields)
    assert all(getattr(cfg, k) == getattr(ExploreConfig.explore_v0(), k) for k in untouched)


def test_a_new_scale_is_one_line() -> None:
    spacing = FreeScale("formation_spacing", 2.0, 8.0, 4.0)
    assert spacing.fields == ("formation_spacing",)
    scales = (*V0_SCALES, spacing)
    values = {**default_scales(scales), "formation_spacing": 6.0}
    assert config_for(values, ExploreConfig.explore_v0(), scales).formation_spacing == 6.0
    ticks = FreeScale("redecision_period", 0, 100, 0, integer=True, grid=(0, 50))
    assert config_for({"redecision_period": 50}, scales=(ticks,)).redecision_period == 50
    assert ticks.grid == (0, 50) and FreeScale("attack_period", 1, 9, 8, integer=True).grid == (8,)


def test_the_declared_table_is_checked() -> None:
    with pytest.raises(ConfigError, match="free scale x: default outside"):
        FreeScale("x", 0.0, 1.0, 2.0)
    with pytest.raises(ConfigError, match="free scale x: grid outside"):
        FreeScale("x", 0, 5, 1, integer=True, grid=(1, 9))


def test_parse_fills_the_defaults_and_rounds() -> None:
    assert parse_scales("step_length=0.08", V0_SCALES) == {
        "map_scale": 0.7,
        "step_length": 0.08,
        "attack_period": 8,
    }
    assert parse_scales(" attack_period = 12 , map_scale=1.00004", V0_SCALES)["map_scale"] == 1.0
    assert parse_scales("attack_period=12.0", V0_SCALES)["attack_period"] == 12


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "speed=1",
            "--evaluate: unknown scale speed; known: map_scale, step_length, attack_period",
        ),
        ("map_scale=3", "--evaluate: map_scale must be a number in [0.5, 1.5], got 3"),
        ("attack_period=8.5", "--evaluate: attack_period must be an integer in [2, 24], got 8.5"),
        ("step_length=fast", "--evaluate: step_length must be a number, got 'fast'"),
        ("step_length=nan", "--evaluate: step_length must be a number in [0.03, 0.2], got nan"),
        ("step_length", "--evaluate: must be comma-separated name=value items, got 'step_length'"),
        ("map_scale=1,map_scale=1", "--evaluate: map_scale given twice"),
    ],
)
def test_bad_scales_are_one_error_naming_the_flag(text: str, message: str) -> None:
    with pytest.raises(ConfigError) as info:
        parse_scales(text, V0_SCALES)
    assert str(info.value) == message


def test_the_explore_v1_scales_sit_on_explore_v1_and_keep_its_layout() -> None:
    from gutree.experiments.calibration.evaluate import candidate_specs
    from gutree.experiments.calibration.scales import FITTED_WORLDS
    from gutree.experiments.trial import spec_config

    world = fitted_world("explore_v1")
    assert world.base() == ExploreConfig.explore_v1()
    assert default_scales(world.scales) == {
        s.name: getattr(ExploreConfig.explore_v1(), s.name) for s in world.scales
    }
    values = {"step_length": 0.2, "attack_period": 4, "disengage_fraction": 0.3}
    specs = candidate_specs(values, 1, 0, world.scales, world_fields=world.fields)
    for spec in specs:
        config = spec_config(spec)
        assert config == ExploreConfig.explore_v1(**values)
        assert config.world == "explore_v1"
    assert set(FITTED_WORLDS) == {"explore_v0", "explore_v1", "explore_v2"}
    with pytest.raises(ConfigError, match=r"--world: must be one of explore_v0, explore_v1, "
                       "explore_v2, got 'explore_v3'"):  # fmt: skip
        fitted_world("explore_v3")


def test_the_explore_v2_scales_sit_on_explore_v2_and_its_fit_counts() -> None:
    world = fitted_world("explore_v2")
    assert world.base() == ExploreConfig.explore_v2()
    assert world.objective == "count"
    assert default_scales(world.scales) == {
        s.name: getattr(ExploreConfig.explore_v2(), s.name) for s in world.scales
    }


def test_a_scan_takes_each_grid_and_evenly_spaced_distinct_values() -> None:
    from gutree.experiments.calibration.scan import scale_values, scan_values

    cont = FreeScale("x", 0.0, 1.0, 0.5, digits=1)
    assert scale_values(cont, 3) == (0.0, 0.5, 1.0)
    assert scale_values(FreeScale("x", 0.0, 1.0, 0.5, digits=0), 5) == (0.0, 1.0)  # rounded
    # a bound with more decimals than the scale's stays the bound, never outside the box
    assert scale_values(FreeScale("x", 0.015, 1.0, 0.5, digits=2), 2) == (0.015, 1.0)
    whole = FreeScale("k", 2, 24, 4, integer=True, grid=(8, 2, 4))
    assert scale_values(whole, 7) == (2, 4, 8)  # an integer scale: its grid, ascending
    points = scan_values((cont, whole), 2)
    assert points == [{"x": x, "k": k} for x in (0.0, 1.0) for k in (2, 4, 8)]

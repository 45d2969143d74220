"""Every simulator parameter is named once and reaches the kernels by name."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np

from gutree.domain.explore import ExploreConfig
from gutree.domain.explore.sim import params
from gutree.domain.explore.sim.params import DERIVED, INDEX, Params, pack_params

#: ExploreConfig fields the tick kernels do not read, and who reads them instead.
NOT_IN_KERNELS = {
    "n_explorers": "array sizes",
    "n_aliens": "array sizes",
    "alien_zone_x_min": "world.initial_state",
    "alien_zone_x_max": "world.initial_state",
    "alien_zone_margin": "world.initial_state",
    "initial_hp": "world.initial_state, the views",
    "communication_range": "the views' communication graph",
    "communication_cost": "Simulator.apply_explorer_orders",
    "explorer_gamma": "the views' abilities",
    "explorer_delta": "the views' abilities",
    "alien_gamma": "the views' abilities",
    "alien_delta": "the views' abilities",
    "n_mountains": "mountains.mountain_polygons",
    "mountain_radius": "mountains.mountain_polygons",
    "mountain_sides": "mountains.mountain_polygons",
    "mountain_gap": "mountains.mountain_polygons",
    "mountain_position": "mountains.mountain_polygons",
    "trace_every": "Simulator (the trace recorder)",
    "disengage": "pack_params, as its code disengage_rule",
    "needs_events": "Simulator (sets watch_hp / watch_energy from the policy)",
    "reach": "pack_params, added to the attack ranges (attack_reaches)",
    "alien_reaction_range": "pack_params, as alien_engage_range (with alien_guard)",
    "nc_reading": "the GUT (NC) policy (gutree.policies.readings)",
    "local_reading": "the QMIX-greedy and GUT (PC) policies (gutree.policies.readings)",
}
RULES = Path(params.__file__).parent


def test_every_other_config_field_reaches_the_kernels() -> None:
    fields = {f.name for f in dataclasses.fields(ExploreConfig)}
    assert fields - set(Params._fields) == set(NOT_IN_KERNELS)
    assert set(Params._fields) - fields == set(DERIVED)


def test_the_vector_holds_each_field_at_its_index() -> None:
    cfg = ExploreConfig.explore_v0(step_length=0.1, attack_period=5, map_width=180.0)
    p = pack_params(cfg)
    assert p.dtype == np.float64 and p.shape == (len(Params._fields),)
    for name in Params._fields:
        if name not in DERIVED:
            assert p[getattr(INDEX, name)] == float(getattr(cfg, name)), name
    assert list(INDEX) == list(range(len(Params._fields)))
    assert p[INDEX.retreat_clear_ticks] == params.retreat_clear_ticks(cfg)


def test_no_literal_parameter_index_in_the_kernels() -> None:
    literal = re.compile(r"\bp\[\s*\d+\s*\]|\b_?[A-Z][A-Z_]*\s*=\s*\d+\s*,\s*\d+.*#.*sync")
    named = re.compile(r"\bp\[I\.(\w+)\]")
    for path in RULES.rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert not literal.search(text), path
        for name in named.findall(text):
            assert name in Params._fields, f"{path.name}: p[I.{name}]"


def test_surface_reach_adds_both_body_radii_to_every_attack_range() -> None:
    centre = ExploreConfig.explore_v1(reach="centre")
    surface = ExploreConfig.explore_v1()
    pc, ps = pack_params(centre), pack_params(surface)
    radii = surface.explorer_body_radius + surface.alien_body_radius
    for name in ("explorer_attack_range", "alien_attack_range"):
        i = Params._fields.index(name)
        assert pc[i] == getattr(centre, name)
        assert ps[i] == getattr(surface, name) + radii
    assert surface.world == "explore_v1"
    assert ExploreConfig(reach="surface").world == "explore_v1"

"""Every simulator parameter is named once (the registry) and reaches the kernels by name."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from gutree.domain.explore import ExploreConfig
from gutree.domain.explore.registry import REGISTRY
from gutree.domain.explore.sim import params
from gutree.domain.explore.sim.params import INDEX, Params, derived_slots, pack_params

RULES = Path(params.__file__).parent
DERIVED = tuple(name for name, _ in REGISTRY.sim_derived)


def test_the_vector_is_the_registry_sim_slots_then_the_derived_ones() -> None:
    held = [p.name for p in REGISTRY.parameters if "sim" in p.vectors]
    assert list(Params._fields) == [*held, *DERIVED]
    assert set(derived_slots(ExploreConfig())) == set(DERIVED)
    for p in REGISTRY.parameters:  # a parameter no kernel reads says who reads it
        assert p.vectors or p.read_by, p.name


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
    for side in ("explorer", "alien"):
        i = Params._fields.index(f"{side}_reach")
        assert pc[i] == getattr(centre, f"{side}_attack_range")
        assert ps[i] == getattr(surface, f"{side}_attack_range") + radii
    assert centre.world == surface.world == "explore_v1"
    assert centre.differences() == {"reach": "centre"}

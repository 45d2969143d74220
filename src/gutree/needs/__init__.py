"""Needs-based utilities of the Explore GUT (paper: Robot Needs Hierarchy; appendix
"The Definitions in Experiments").

- :func:`winning_probability` and :func:`level1_matrix`: W (level 1).
- :func:`energy_cost_full` / :func:`energy_cost_closed`: E (level 2).
- :func:`hp_cost_full` / :func:`hp_cost_closed`: H (level 3).
- :func:`abilities`: ``t = gamma*e``, ``r = delta*e`` (or ``delta*hp``).
- :mod:`gutree.needs.hierarchy`: safety and basic needs and the gating rule.
- :class:`NeedsConfig`: all coefficients. See docs/needs.md.
"""

from gutree.needs.ability import abilities
from gutree.needs.config import NeedsConfig
from gutree.needs.energy import energy_cost, energy_cost_closed, energy_cost_full
from gutree.needs.hierarchy import (
    basic_expectation,
    gate_formation,
    needs_expectation,
    needs_levels,
    safety_expectation,
)
from gutree.needs.hp import area_scale, hp_cost, hp_cost_closed, hp_cost_full
from gutree.needs.poisson import poisson_first_moment
from gutree.needs.winning import level1_matrix, winning_probability

__all__ = [
    "NeedsConfig",
    "abilities",
    "area_scale",
    "basic_expectation",
    "energy_cost",
    "energy_cost_closed",
    "energy_cost_full",
    "gate_formation",
    "hp_cost",
    "hp_cost_closed",
    "hp_cost_full",
    "level1_matrix",
    "needs_expectation",
    "needs_levels",
    "poisson_first_moment",
    "safety_expectation",
    "winning_probability",
]

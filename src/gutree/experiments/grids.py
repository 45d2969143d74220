"""The paper's experiment grids and arbitrary sweep grids.

Interaction experiment (paper, "Interaction Experiments"): GUT (NC), QMIX-greedy, GUT (PC),
GUT (FC) x 20v30, 25v25, 30v20, no mountains, self-interested aliens, complete information.

Information experiment (paper, "Information Prediction"): GUT (FC) x complete / linear /
polynomial (+ the learned predictor, beyond the paper) x 20:30, 20:25, 25:25, 25:20, 30:20,
no mountains, self-interested aliens; and 25:25 with two mountains and QMIX-style aliens
for every information model.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from itertools import product

from gutree.errors import ConfigError
from gutree.experiments.spec import Cell, Scalar, freeze_overrides
from gutree.policies.registry import takes_decision_model

INTERACTION_POLICIES: tuple[str, ...] = ("gut-nc", "qmix-greedy", "gut-pc", "gut-fc")
#: The obvious baselines played beside the paper's policies (not in the paper).
INTERACTION_BASELINES: tuple[str, ...] = ("rush", "nearest")
INTERACTION_RATIOS: tuple[tuple[int, int], ...] = ((20, 30), (25, 25), (30, 20))
PAPER_INFOS: tuple[str, ...] = ("complete", "linear", "poly")
EXTRA_INFOS: tuple[str, ...] = ("learned",)
INFORMATION_RATIOS: tuple[tuple[int, int], ...] = ((20, 30), (20, 25), (25, 25), (25, 20), (30, 20))
MOUNTAIN_RATIO: tuple[int, int] = (25, 25)
MOUNTAIN_COUNT = 2


def interaction_cells() -> list[Cell]:
    """The 18 cells of the interaction experiment (ratio-major, policy-minor): the
    paper's four policies and the two baselines."""
    return [
        Cell("interaction", e, a, policy, "self", "complete", 0)
        for (e, a), policy in product(
            INTERACTION_RATIOS, INTERACTION_POLICIES + INTERACTION_BASELINES
        )
    ]


def information_cells(include_learned: bool = True) -> list[Cell]:
    """GUT (FC) x information models x the five ratios (no mountains, self aliens)."""
    infos = PAPER_INFOS + (EXTRA_INFOS if include_learned else ())
    return [
        Cell("information", e, a, "gut-fc", "self", info, 0)
        for (e, a), info in product(INFORMATION_RATIOS, infos)
    ]


def mountain_cells(include_learned: bool = True) -> list[Cell]:
    """25:25, two mountains, QMIX-style aliens, GUT (FC) x information models."""
    infos = PAPER_INFOS + (EXTRA_INFOS if include_learned else ())
    e, a = MOUNTAIN_RATIO
    return [
        Cell("mountains", e, a, "gut-fc", "qmix-greedy", info, MOUNTAIN_COUNT) for info in infos
    ]


def paper_cells(include_learned: bool = True) -> list[Cell]:
    """Every cell ``gutree reproduce`` runs: interaction, information and mountains."""
    return (
        interaction_cells() + information_cells(include_learned) + mountain_cells(include_learned)
    )


def _check_names(field: str, values: Sequence[str]) -> None:
    if not values:
        raise ConfigError(f"{field}: must name at least one value")
    if len(set(values)) != len(values):
        raise ConfigError(f"{field}: duplicate values in {list(values)}")


def sweep_cells(
    explorers: Sequence[int],
    aliens: Sequence[int],
    policies: Sequence[str],
    alien_policies: Sequence[str] = ("self",),
    infos: Sequence[str] = ("complete",),
    mountains: Sequence[int] = (0,),
    overrides: Mapping[str, Scalar] | None = None,
    decision_model: str = "paper",
) -> list[Cell]:
    """The full cross product of the given values, as ``"sweep"`` cells; ``decision_model``
    applies to the policies that read a GUT (the others keep ``paper``)."""
    for name, ints in (("explorers", explorers), ("aliens", aliens), ("mountains", mountains)):
        if not ints:
            raise ConfigError(f"{name}: must name at least one value")
        if len(set(ints)) != len(ints):
            raise ConfigError(f"{name}: duplicate values in {list(ints)}")
    _check_names("policies", policies)
    _check_names("alien_policies", alien_policies)
    _check_names("info", infos)
    frozen = freeze_overrides(overrides)
    reads_gut = (
        {p for p in policies if takes_decision_model(p)} if decision_model != "paper" else set()
    )
    return [
        Cell("sweep", e, a, p, ap, i, m, frozen, decision_model if p in reads_gut else "paper")
        for e, a, p, ap, i, m in product(
            explorers, aliens, policies, alien_policies, infos, mountains
        )
    ]

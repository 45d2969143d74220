"""Frozen trial specifications and the cell they belong to.

A :class:`Cell` is one configuration of the paper's grid (team sizes, explorer policy,
alien policy, information model, mountains, config overrides); a :class:`TrialSpec` is one
trial of a cell with its seed. Both are hashable, picklable and cheap to send to workers.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from gutree.domain.explore.gut.models import check_decision_model
from gutree.errors import ConfigError
from gutree.experiments.seeds import trial_seed
from gutree.limits import ALIENS, EXPLORERS

#: Scalar values allowed as simulator-config overrides (kept sorted as a tuple of pairs).
Scalar = bool | int | float | str
Overrides = tuple[tuple[str, Scalar], ...]


def freeze_overrides(overrides: Mapping[str, Scalar] | None) -> Overrides:
    """Return ``overrides`` as a sorted tuple of ``(key, value)`` pairs (hashable)."""
    if not overrides:
        return ()
    return tuple(sorted(overrides.items()))


@dataclass(frozen=True)
class Cell:
    """One cell of an experiment grid.

    Parameters
    ----------
    experiment
        Which experiment the cell belongs to: ``"interaction"``, ``"information"``,
        ``"mountains"`` or ``"sweep"``.
    explorers, aliens
        Team sizes, within ``gutree.limits``.
    policy, alien_policy, info
        Registry names of the explorer policy, the alien policy and the information model.
    mountains
        Number of mountains (>= 0).
    overrides
        Simulator-config overrides, sorted ``(key, value)`` pairs.
    decision_model
        How the GUT policies read their tree (``paper`` or ``authors-code``,
        ``docs/explore-gut.md``); the cell id names it when it is not ``paper``.
    """

    experiment: str
    explorers: int
    aliens: int
    policy: str
    alien_policy: str
    info: str
    mountains: int = 0
    overrides: Overrides = field(default=())
    decision_model: str = "paper"

    def __post_init__(self) -> None:
        check_decision_model(self.decision_model, "decision_model")
        EXPLORERS.check("explorers", self.explorers)
        ALIENS.check("aliens", self.aliens)
        if self.mountains < 0:
            raise ConfigError(f"mountains: must be >= 0, got {self.mountains}")

    @property
    def ratio(self) -> str:
        """The paper's ``E:A`` label, e.g. ``"20:30"``."""
        return f"{self.explorers}:{self.aliens}"

    @property
    def cell_id(self) -> str:
        """Stable identifier: experiment, sizes, policies, info, mountains, overrides."""
        base = (
            f"{self.experiment}/{self.explorers}v{self.aliens}/{self.policy}"
            f"/{self.alien_policy}/{self.info}/m{self.mountains}"
        )
        if self.overrides:
            base += "/" + ",".join(f"{k}={v}" for k, v in self.overrides)
        if self.decision_model != "paper":
            base += f"/{self.decision_model}"
        return base


@dataclass(frozen=True)
class TrialSpec:
    """Everything a trial depends on; the record is a pure function of it."""

    cell: str
    trial: int
    seed: int
    explorers: int
    aliens: int
    policy: str
    alien_policy: str
    info: str
    mountains: int = 0
    overrides: Overrides = field(default=())
    decision_model: str = "paper"

    @property
    def key(self) -> tuple[str, int]:
        """``(cell, trial)``, the identity of a trial in a store."""
        return (self.cell, self.trial)

    def identity(self) -> dict[str, str | int]:
        """The leading record columns (everything but the overrides)."""
        return {
            "cell": self.cell,
            "trial": self.trial,
            "seed": self.seed,
            "explorers": self.explorers,
            "aliens": self.aliens,
            "policy": self.policy,
            "alien_policy": self.alien_policy,
            "info": self.info,
            "mountains": self.mountains,
        }


def spec_for(cell: Cell, trial: int, root_seed: int) -> TrialSpec:
    """The spec of trial ``trial`` of ``cell`` under ``root_seed``."""
    return make_spec(cell, trial, trial_seed(root_seed, cell.cell_id, trial))


def make_spec(cell: Cell, trial: int, seed: int) -> TrialSpec:
    """The spec of trial ``trial`` of ``cell`` with the trial seed ``seed`` itself."""
    return TrialSpec(
        cell=cell.cell_id,
        trial=trial,
        seed=seed,
        explorers=cell.explorers,
        aliens=cell.aliens,
        policy=cell.policy,
        alien_policy=cell.alien_policy,
        info=cell.info,
        mountains=cell.mountains,
        overrides=cell.overrides,
        decision_model=cell.decision_model,
    )


def expand_specs(cells: Iterable[Cell], trials: int, root_seed: int) -> list[TrialSpec]:
    """All trial specs of ``cells`` (``trials`` each), in (cell order, trial) order."""
    if trials < 1:
        raise ConfigError(f"trials: must be >= 1, got {trials}")
    cells = list(cells)
    ids = [c.cell_id for c in cells]
    if len(set(ids)) != len(ids):
        raise ConfigError("cells: duplicate cell ids in the grid")
    return [spec_for(c, t, root_seed) for c in cells for t in range(trials)]

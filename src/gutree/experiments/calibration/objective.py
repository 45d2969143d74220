"""The calibration objective: per-trial means against the authors', in standard errors.

For each policy and each statistic of :data:`STATISTICS`, both sides (ours, the
authors') are summarised by the mean of a per-trial value, its sample standard deviation
``sd`` (``ddof = 1``; 0 for a single trial) and a **floored standard error**::

    se = max(sd, floor) / sqrt(n)        (n = that side's trials with a value)

with ``floor`` = 0.2 for the win rate, 0.1 for the attack share, 1 for the counts
(explorers lost, aliens killed) and 50 for the energy and the HP spent (the
calibration's target, docs/calibration.md). The floor is applied to each side
separately; it keeps a side whose trials all agree (GUT (FC) and QMIX won 10 of 10: sd
0) from making every difference infinitely significant. The standardized difference is
``z = (mean_ours - mean_authors) / sqrt(se_ours**2 + se_authors**2)`` and the objective
is the sum of ``z**2`` over every (policy, statistic) pair where both sides have a value.

The attack share of a trial is ``attack_orders / (attack_orders + defend_orders)``; a
trial without those keys, or with no order at all, has no value, and a side with no trial
with a value leaves that statistic out of the objective (reported as not available).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

Record = Mapping[str, Any]
#: A per-trial value; ``None`` when the trial has none.
Extract = Callable[[Record], float | None]

#: Within this many combined standard errors, a statistic "agrees" (acceptance 1).
AGREE_Z = 2.0


def _key(name: str) -> Extract:
    def value(record: Record) -> float | None:
        raw = record.get(name)
        return None if raw is None else float(raw)

    return value


def attack_share(record: Record) -> float | None:
    """``attack_orders / (attack_orders + defend_orders)``; ``None`` if not available."""
    attack, defend = record.get("attack_orders"), record.get("defend_orders")
    if attack is None or defend is None or attack + defend <= 0:
        return None
    return float(attack) / float(attack + defend)


@dataclass(frozen=True)
class Statistic:
    """One statistic of the fit: a per-trial value and the floor of its SD."""

    name: str
    value: Extract
    floor: float


#: The six statistics, in the order of the fit table.
STATISTICS: tuple[Statistic, ...] = (
    Statistic("win_rate", _key("won"), 0.2),
    Statistic("explorers_lost", _key("explorers_lost"), 1.0),
    Statistic("aliens_killed", _key("aliens_killed"), 1.0),
    Statistic("explorer_energy_spent", _key("explorer_energy_spent"), 50.0),
    Statistic("explorer_hp_spent", _key("explorer_hp_spent"), 50.0),
    Statistic("attack_share", attack_share, 0.1),
)


def floored_se(sd: float, n: int, floor: float) -> float:
    """The standard error of a mean of ``n`` trials with the SD floored: ``max(sd, floor)
    / sqrt(n)``."""
    if n < 1:
        raise ValueError(f"n: must be >= 1, got {n}")
    return max(sd, floor) / math.sqrt(n)


@dataclass(frozen=True)
class Summary:
    """One side's mean, sample SD and floored SE of a statistic over ``n`` trials."""

    n: int
    mean: float
    sd: float
    se: float


def summarise(stat: Statistic, records: Sequence[Record]) -> Summary | None:
    """The summary of ``stat`` over ``records`` (``None`` if no trial has a value)."""
    values = [v for v in (stat.value(r) for r in records) if v is not None]
    n = len(values)
    if n == 0:
        return None
    mean = math.fsum(values) / n
    sd = math.sqrt(math.fsum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return Summary(n=n, mean=mean, sd=sd, se=floored_se(sd, n, stat.floor))


@dataclass(frozen=True)
class FitRow:
    """One line of the fit table: a policy, a statistic, both sides and ``z``."""

    policy: str
    statistic: str
    ours: Summary | None
    authors: Summary | None

    @property
    def z(self) -> float | None:
        """The standardized difference, or ``None`` if a side has no value."""
        if self.ours is None or self.authors is None:
            return None
        combined = math.sqrt(self.ours.se**2 + self.authors.se**2)
        return (self.ours.mean - self.authors.mean) / combined


@dataclass(frozen=True)
class FitTable:
    """The fit table of one candidate world: every (policy, statistic) row."""

    rows: tuple[FitRow, ...]

    @property
    def zs(self) -> list[float]:
        """The available ``z`` values, in row order."""
        return [z for z in (r.z for r in self.rows) if z is not None]

    @property
    def objective(self) -> float:
        """The sum of squared standardized differences over the available rows."""
        return math.fsum(z * z for z in self.zs)

    @property
    def terms(self) -> int:
        """How many rows enter the objective."""
        return len(self.zs)

    @property
    def agree(self) -> int:
        """How many rows lie within :data:`AGREE_Z` combined standard errors."""
        return sum(1 for z in self.zs if abs(z) <= AGREE_Z)


def fit_table(
    ours: Mapping[str, Sequence[Record]], authors: Mapping[str, Sequence[Record]]
) -> FitTable:
    """The fit table of our records against the authors', per policy (in ``ours``' order)."""
    rows = [
        FitRow(policy, stat.name, summarise(stat, ours[policy]), summarise(stat, authors[policy]))
        for policy in ours
        for stat in STATISTICS
    ]
    return FitTable(tuple(rows))


def objective(
    ours: Mapping[str, Sequence[Record]], authors: Mapping[str, Sequence[Record]]
) -> float:
    """The calibration objective (see the module docstring)."""
    return fit_table(ours, authors).objective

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

**Two objectives** (:data:`OBJECTIVES`, named in a world's calibration declaration):

- ``sum-z2``, the fits of explore_v0 and explore_v1: ``sum z**2``. One statistic far out
  (GUT (NC)'s attack share, z**2 of 195-272 in explore_v1) then holds the minimum far from
  the point where most statistics agree.
- ``count``, explore_v2's, chosen and frozen before its fit (docs/calibration.md, "The
  count objective"): ``100 * (statistics outside 2 combined SE) + sum min(z**2, 4)``.
  Its minimum is where the most statistics agree (each disagreeing one costs 100, more
  than the 72 that 18 capped terms can add together); among points with the same count,
  the agreeing statistics nearest the records win, and a disagreeing statistic counts
  the same however far out it is. The uncapped ``sum z**2`` is reported beside it.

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
#: What one disagreeing statistic costs in the ``count`` objective: more than the capped
#: terms of all 18 together (18 * AGREE_Z**2 = 72), so fewer disagreeing always wins.
COUNT_WEIGHT = 100.0
#: The objectives a world's fit may minimise (module docstring).
OBJECTIVES = ("sum-z2", "count")


def check_objective(name: str, flag: str = "objective") -> str:
    """``name`` if it is one of :data:`OBJECTIVES`, else a ValueError naming ``flag``."""
    if name not in OBJECTIVES:
        raise ValueError(f"{flag}: must be one of {', '.join(OBJECTIVES)}, got {name!r}")
    return name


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
    def capped(self) -> float:
        """``sum min(z**2, AGREE_Z**2)``: each statistic's squared z, capped at the edge of
        agreement."""
        return math.fsum(min(z * z, AGREE_Z * AGREE_Z) for z in self.zs)

    @property
    def count_objective(self) -> float:
        """The ``count`` objective: ``COUNT_WEIGHT * disagreeing + capped`` (module
        docstring)."""
        return COUNT_WEIGHT * (self.terms - self.agree) + self.capped

    def value(self, name: str) -> float:
        """The objective called ``name`` (:data:`OBJECTIVES`) of this table."""
        check_objective(name)
        return self.count_objective if name == "count" else self.objective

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

"""A scan of the free scales' whole box: can any setting meet the target at all?

A fit follows the objective downhill from one start and reports where it stopped. A scan
answers the question the fit cannot: over the whole box of the free scales, how many of
the 18 statistics can agree with the authors' records at once, and how near can each
statistic get on its own. ``gutree calibrate --scan K`` (``docs/calibration.md``).

The points are the product, in the world's declared order, of every integer scale's grid
and ``K`` evenly spaced values of every continuous scale over its bounds (rounded to its
decimals). Each point's trials are those of a fit (the same specs and common random
numbers, :class:`~gutree.experiments.calibration.evaluate.CandidateEvaluator`), so a
scan point and a fit's candidate with the same values give the same table.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from gutree.errors import ConfigError
from gutree.experiments.calibration.evaluate import CandidateEvaluator, TrialPool
from gutree.experiments.calibration.fit import DEFAULT_WORLD, check_run
from gutree.experiments.calibration.objective import AGREE_Z, FitRow, FitTable
from gutree.experiments.calibration.scales import FittedWorld, FreeScale, Value
from gutree.experiments.trial import TrialFn

#: Fewest values a continuous scale takes in a scan (its two bounds).
MIN_POINTS = 2
#: Most values a continuous scale takes in a scan (a scan is a product: keep it finite).
MAX_POINTS = 12


@dataclass(frozen=True)
class ScanPoint:
    """One point of the box and its fit table."""

    index: int
    scales: tuple[tuple[str, Value], ...]
    table: FitTable
    #: per policy with a choice of readings, the one this point picked
    readings: Mapping[str, Mapping[str, object]] = field(default_factory=dict)

    @property
    def values(self) -> dict[str, Value]:
        """The point's scales as a dict."""
        return dict(self.scales)


@dataclass(frozen=True)
class Reach:
    """How near one statistic gets over the scan: the range of our means and the
    smallest ``|z|`` (with the point that gives it)."""

    policy: str
    statistic: str
    authors_mean: float | None
    low: float | None
    high: float | None
    best_abs_z: float | None
    best_point: int | None

    @property
    def reachable(self) -> bool:
        """The statistic agrees (``|z| <= 2``) at one point of the scan or another."""
        return self.best_abs_z is not None and self.best_abs_z <= AGREE_Z


@dataclass(frozen=True)
class ScanResult:
    """Every point of a scan, in scan order."""

    world: str
    decision_model: str
    trials: int
    seed: int
    points_per_scale: int
    points: tuple[ScanPoint, ...]
    axes: tuple[tuple[str, int], ...] = ()
    #: the world's objective (``sum-z2`` or ``count``)
    objective: str = "sum-z2"

    @property
    def best_objective(self) -> ScanPoint:
        """The point with the smallest objective (the world's; the first on a tie)."""
        return min(self.points, key=lambda p: p.table.value(self.objective))

    @property
    def most_agreeing(self) -> ScanPoint:
        """The point with the most statistics within two combined standard errors
        (ties: the smaller objective, then the first)."""
        return min(self.points, key=lambda p: (-p.table.agree, p.table.value(self.objective)))

    def reach(self) -> list[Reach]:
        """Per fit-table row (in table order): how near it gets anywhere in the scan."""
        out = []
        for k, first in enumerate(self.points[0].table.rows):
            rows: list[tuple[int, FitRow]] = [(p.index, p.table.rows[k]) for p in self.points]
            means = [r.ours.mean for _, r in rows if r.ours is not None]
            scored = [(abs(r.z), i) for i, r in rows if r.z is not None]
            best = min(scored) if scored else None
            out.append(
                Reach(
                    first.policy,
                    first.statistic,
                    None if first.authors is None else first.authors.mean,
                    min(means) if means else None,
                    max(means) if means else None,
                    None if best is None else best[0],
                    None if best is None else best[1],
                )
            )
        return out


def scale_values(scale: FreeScale, points: int) -> tuple[Value, ...]:
    """The values one scale takes in a scan: an integer scale's grid (ascending), or
    ``points`` evenly spaced values over a continuous scale's bounds, rounded to its
    decimals (a bound with more decimals stays the bound) and distinct (values that round
    together count once, so an axis may hold fewer than ``points``)."""
    if scale.integer:
        return tuple(sorted(set(scale.grid)))
    raw = np.linspace(scale.low, scale.high, points)
    rounded = (min(max(round(float(v), scale.digits), scale.low), scale.high) for v in raw)
    return tuple(dict.fromkeys(rounded))


def scan_values(scales: Sequence[FreeScale], points: int) -> list[dict[str, Value]]:
    """Every point of the scan (the product of :func:`scale_values`, first scale slowest)."""
    if not MIN_POINTS <= points <= MAX_POINTS:
        raise ConfigError(
            f"--scan: points per continuous scale must be an integer in "
            f"[{MIN_POINTS}, {MAX_POINTS}], got {points}"
        )
    axes = [scale_values(s, points) for s in scales]
    names = [s.name for s in scales]
    return [dict(zip(names, combo, strict=True)) for combo in itertools.product(*axes)]


OnPoint = Callable[[ScanPoint, int], None]


def scan_scales(
    points: int,
    trials: int,
    seed: int,
    workers: int = 1,
    trial_fn: TrialFn | None = None,
    decision_model: str = "paper",
    world: FittedWorld = DEFAULT_WORLD,
    on_point: OnPoint | None = None,
) -> ScanResult:
    """Evaluate every point of the scan of ``world``'s free scales (module docstring);
    ``on_point(point, total)`` is called after each one (progress)."""
    check_run(trials, seed, workers)
    grid = scan_values(world.scales, points)
    done = []
    with TrialPool(workers, trial_fn) as pool:
        evaluator = CandidateEvaluator(pool, trials, seed, world.scales, decision_model,
                                       world.fields, world.objective,
                                       world.readings)  # fmt: skip
        for k, values in enumerate(grid, start=1):
            point = ScanPoint(k, tuple((s.name, values[s.name]) for s in world.scales),
                              evaluator.table(values), evaluator.picks_of(values))  # fmt: skip
            done.append(point)
            if on_point is not None:
                on_point(point, len(grid))
    axes = tuple((s.name, len(scale_values(s, points))) for s in world.scales)
    return ScanResult(world.name, decision_model, trials, seed, points, tuple(done), axes,
                      world.objective)  # fmt: skip

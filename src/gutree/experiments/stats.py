"""Statistics: Wilson intervals for win rates, seeded bootstrap intervals for costs.

Cost per win is computed as the authors did: the total of a cost over all trials of a
cell divided by the number of wins (``docs/reference.md``, "How the
paper's numbers were computed"). With no win it is *not available* (``None``, printed
``n/a``), never 0 or infinity. Per-kill costs are totals over the cell divided by the
aliens killed, with the same rule for no kill.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gutree.errors import ConfigError
from gutree.experiments.seeds import cell_key

DEFAULT_BOOT = 2000
CONFIDENCE = 0.95


@dataclass(frozen=True)
class Interval:
    """A point estimate and a two-sided interval; all ``None`` when not available."""

    estimate: float | None
    low: float | None
    high: float | None
    #: Why the bounds are not shown (e.g. too few wins for an interval); "" when they are.
    note: str = ""

    @property
    def available(self) -> bool:
        """Whether the estimate exists (e.g. a cost per win needs at least one win)."""
        return self.estimate is not None

    def excludes_zero(self) -> int:
        """+1 if the interval lies above 0, -1 if below, 0 if it contains 0 or is n/a."""
        if self.low is None or self.high is None:
            return 0
        if self.low > 0:
            return 1
        if self.high < 0:
            return -1
        return 0

    def format(self, digits: int = 2, percent: bool = False) -> str:
        """``"12.34 [10.00, 14.50]"`` (or percentages), ``"n/a"`` when not available,
        ``"12.34 (note)"`` when the interval carries a note."""
        if self.estimate is None:
            return "n/a"
        scale, suffix = (100.0, "%") if percent else (1.0, "")
        est = f"{self.estimate * scale:.{digits}f}{suffix}"
        if self.note:
            return f"{est} ({self.note})"
        if self.low is None or self.high is None:
            return est
        return f"{est} [{self.low * scale:.{digits}f}, {self.high * scale:.{digits}f}]"


NA = Interval(None, None, None)

#: Relative tolerance of "a bound equals the estimate" in :func:`too_few_for_interval`.
DEGENERATE_RTOL = 1e-9
#: Fewest trials with a positive denominator (won trials, trials with a kill) for an interval.
MIN_POSITIVE = 2
TOO_FEW_WINS = "too few wins for an interval"
TOO_FEW_KILLS = "too few kills for an interval"


def too_few_for_interval(interval: Interval, positives: int) -> bool:
    """Whether a *bootstrap* ratio interval is too thin to be shown as an interval.

    ``positives`` is the number of the cell's trials with a positive denominator (won
    trials for a cost per win, trials with a kill for a cost per kill). The rule: the
    estimate exists, and either ``positives < MIN_POSITIVE``, or a bound is missing, or a
    bound equals the estimate to within ``DEGENERATE_RTOL`` (relative, 1e-9 absolute at
    least). With one won trial every resample's ratio is the resampled cost over the number
    of copies of that one trial, so the percentiles measure the draw, not the cost of a
    win, and a bound often lands exactly on the estimate (``5650.04 [1650.04, 5650.04]``
    from 1 win in 3 trials). Not for Wilson win-rate intervals, whose bound is the
    estimate at 0 or n wins by construction.
    """
    est = interval.estimate
    if est is None:
        return False
    if positives < MIN_POSITIVE or interval.low is None or interval.high is None:
        return True
    tol = DEGENERATE_RTOL * max(1.0, abs(est))
    return abs(interval.low - est) <= tol or abs(interval.high - est) <= tol


def mark_thin(interval: Interval, positives: int, note: str = TOO_FEW_WINS) -> Interval:
    """``interval`` with ``note`` set when :func:`too_few_for_interval` holds."""
    if too_few_for_interval(interval, positives):
        return replace(interval, note=note)
    return interval


def z_value(confidence: float = CONFIDENCE) -> float:
    """The two-sided standard normal quantile for ``confidence``."""
    if not 0.0 < confidence < 1.0:
        raise ConfigError(f"confidence: must be in (0, 1), got {confidence}")
    from scipy.stats import norm

    return float(norm.ppf(0.5 + confidence / 2.0))


def wilson(wins: int, n: int, confidence: float = CONFIDENCE) -> Interval:
    """Wilson score interval of a binomial proportion ``wins / n``."""
    if n < 1:
        raise ConfigError(f"n: must be >= 1, got {n}")
    if not 0 <= wins <= n:
        raise ConfigError(f"wins: must be in [0, {n}], got {wins}")
    z = z_value(confidence)
    p = wins / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return Interval(p, max(0.0, centre - half), min(1.0, centre + half))


def newcombe_difference(
    wins1: int, n1: int, wins2: int, n2: int, confidence: float = CONFIDENCE
) -> Interval:
    """Newcombe's hybrid score interval for ``p1 - p2`` (from the two Wilson intervals)."""
    a, b = wilson(wins1, n1, confidence), wilson(wins2, n2, confidence)
    assert a.estimate is not None and b.estimate is not None
    assert a.low is not None and a.high is not None and b.low is not None and b.high is not None
    d = a.estimate - b.estimate
    low = d - math.sqrt((a.estimate - a.low) ** 2 + (b.high - b.estimate) ** 2)
    high = d + math.sqrt((a.high - a.estimate) ** 2 + (b.estimate - b.low) ** 2)
    return Interval(d, low, high)


def ratio_of_totals(numerator: ArrayLike, denominator: ArrayLike) -> float | None:
    """``sum(numerator) / sum(denominator)``; ``None`` when the denominator sums to 0."""
    den = float(np.sum(np.asarray(denominator, dtype=float)))
    if den <= 0.0:
        return None
    return float(np.sum(np.asarray(numerator, dtype=float))) / den


def bootstrap_rng(seed: int, label: str) -> np.random.Generator:
    """The Generator of one bootstrap, from the run's root seed and a label."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(cell_key(label),)))


def _boot_ratios(
    num: NDArray[np.float64], den: NDArray[np.float64], rng: np.random.Generator, n_boot: int
) -> NDArray[np.float64]:
    idx = rng.integers(0, num.size, size=(n_boot, num.size))
    nums = num[idx].sum(axis=1)
    dens = den[idx].sum(axis=1)
    out = np.full(n_boot, np.nan)
    ok = dens > 0
    out[ok] = nums[ok] / dens[ok]
    return out


def _as_pair(numerator: ArrayLike, denominator: ArrayLike) -> tuple[NDArray[np.float64], ...]:
    num = np.asarray(numerator, dtype=float)
    den = np.asarray(denominator, dtype=float)
    if num.shape != den.shape or num.ndim != 1 or num.size == 0:
        raise ConfigError("bootstrap: numerator and denominator must be equal-length 1-d, n >= 1")
    return num, den


def _percentile(values: NDArray[np.float64], confidence: float) -> tuple[float, float] | None:
    ok = values[~np.isnan(values)]
    if ok.size == 0:
        return None
    alpha = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(ok, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


def bootstrap_ratio(
    numerator: ArrayLike,
    denominator: ArrayLike,
    rng: np.random.Generator,
    n_boot: int = DEFAULT_BOOT,
    confidence: float = CONFIDENCE,
) -> Interval:
    """Ratio of totals with a percentile bootstrap interval over trials.

    Resamples whose denominator sums to 0 (no win, no kill) have no ratio and are left out
    of the percentiles; with no positive denominator at all the result is n/a.
    """
    num, den = _as_pair(numerator, denominator)
    est = ratio_of_totals(num, den)
    if est is None:
        return NA
    bounds = _percentile(_boot_ratios(num, den, rng, n_boot), confidence)
    if bounds is None:
        return Interval(est, None, None)
    return Interval(est, bounds[0], bounds[1])


def bootstrap_ratio_difference(
    a: tuple[ArrayLike, ArrayLike],
    b: tuple[ArrayLike, ArrayLike],
    rng: np.random.Generator,
    n_boot: int = DEFAULT_BOOT,
    confidence: float = CONFIDENCE,
) -> Interval:
    """``ratio(a) - ratio(b)`` (ratios of totals), cells resampled independently."""
    num_a, den_a = _as_pair(*a)
    num_b, den_b = _as_pair(*b)
    ra, rb = ratio_of_totals(num_a, den_a), ratio_of_totals(num_b, den_b)
    if ra is None or rb is None:
        return NA
    diffs = _boot_ratios(num_a, den_a, rng, n_boot) - _boot_ratios(num_b, den_b, rng, n_boot)
    bounds = _percentile(diffs, confidence)
    if bounds is None:
        return Interval(ra - rb, None, None)
    return Interval(ra - rb, bounds[0], bounds[1])


def mean_interval(
    values: Sequence[float],
    rng: np.random.Generator,
    n_boot: int = DEFAULT_BOOT,
    confidence: float = CONFIDENCE,
) -> Interval:
    """Mean with a percentile bootstrap interval; n/a for no values."""
    arr = np.asarray(values, dtype=float)
    if arr.size == 0:
        return NA
    return bootstrap_ratio(arr, np.ones_like(arr), rng, n_boot, confidence)

"""The optimiser: screen the integer scales on a grid, then Nelder-Mead on the others.

1. **Screen.** Every combination of the integer scales' ``grid`` values (the default
   combination first) is evaluated with the continuous scales at their defaults.
2. **Refine.** For the ``refine`` best combinations (fewest objective), scipy's bounded
   Nelder-Mead minimises over the continuous scales, mapped linearly onto the unit cube
   (``0`` = the lower bound, ``1`` = the upper), from the defaults with an initial simplex
   step of ``SIMPLEX_STEP`` along each axis; the budget left is shared between them.
3. **Best.** The evaluated point with the smallest objective (the first one on a tie).

A point is rounded (``FreeScale.digits``) before it is evaluated, and an evaluation is
cached, so a revisited point costs nothing and is not counted. ``budget`` caps the number
of distinct evaluations. Nothing here is random: with a deterministic objective (common
random numbers: the same seeds for every candidate) two runs give the same fit.
"""

from __future__ import annotations

import contextlib
import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from gutree.errors import ConfigError
from gutree.experiments.calibration.scales import FreeScale, Scales, Value

ObjectiveFn = Callable[[Scales], float]
#: Called after each new evaluation.
OnEvaluation = Callable[["Evaluation"], None]

#: Initial simplex step of Nelder-Mead, as a fraction of each scale's range.
SIMPLEX_STEP = 0.15
#: Nelder-Mead's tolerances on the unit cube and on the objective.
XATOL = 1e-3
FATOL = 1e-3


@dataclass(frozen=True)
class Evaluation:
    """One evaluated point: its number (from 1), the stage, the scales, the objective."""

    index: int
    stage: str
    scales: tuple[tuple[str, Value], ...]
    objective: float

    @property
    def values(self) -> Scales:
        """The scales as a dict."""
        return dict(self.scales)


@dataclass(frozen=True)
class FitOutcome:
    """The best evaluation and every evaluation, in order."""

    best: Evaluation
    evaluations: tuple[Evaluation, ...]


class _BudgetSpent(Exception):
    """Raised inside Nelder-Mead when the evaluation budget is spent."""


class _Evaluator:
    """Cached, counted evaluations of the objective at rounded points.

    A new point past ``stop`` distinct evaluations raises :class:`_BudgetSpent`.
    """

    def __init__(self, scales: Sequence[FreeScale], fn: ObjectiveFn, budget: int,
                 on_evaluation: OnEvaluation | None) -> None:  # fmt: skip
        self.scales, self.fn, self.budget, self.stop = list(scales), fn, budget, budget
        self.on_evaluation = on_evaluation
        self.cache: dict[tuple[tuple[str, Value], ...], float] = {}
        self.history: list[Evaluation] = []

    @property
    def left(self) -> int:
        return self.budget - len(self.history)

    def __call__(self, values: Mapping[str, float], stage: str) -> float:
        point = tuple((s.name, s.check(values[s.name])) for s in self.scales)
        if point in self.cache:
            return self.cache[point]
        if len(self.history) >= min(self.stop, self.budget):
            raise _BudgetSpent
        value = float(self.fn(dict(point)))
        self.cache[point] = value
        record = Evaluation(len(self.history) + 1, stage, point, value)
        self.history.append(record)
        if self.on_evaluation is not None:
            self.on_evaluation(record)
        return value


def _default_first(grid: Sequence[int], default: int) -> list[int]:
    """``grid`` sorted, with ``default`` (if in it) moved to the front."""
    return sorted(grid, key=lambda g: (g != default, g))


def _combinations(scales: Sequence[FreeScale]) -> list[dict[str, int]]:
    """Every combination of the integer scales' grids, the defaults' first."""
    ints = [s for s in scales if s.integer]
    grids = [_default_first(s.grid, int(s.default)) for s in ints]
    names = [s.name for s in ints]
    return [dict(zip(names, combo, strict=True)) for combo in itertools.product(*grids)]


def _initial_simplex(start: np.ndarray) -> np.ndarray:
    """``start`` and one vertex ``SIMPLEX_STEP`` away along each axis, inside the cube."""
    vertices = [start]
    for i in range(start.size):
        vertex = start.copy()
        step = SIMPLEX_STEP if start[i] + SIMPLEX_STEP <= 1.0 else -SIMPLEX_STEP
        vertex[i] += step
        vertices.append(vertex)
    return np.array(vertices)


def _refine(ev: _Evaluator, fixed: Mapping[str, int], budget: int) -> None:
    """Bounded Nelder-Mead over the continuous scales, the integer ones ``fixed``."""
    free = [s for s in ev.scales if not s.integer]
    if not free or budget <= 0:
        return
    low = np.array([s.low for s in free])
    span = np.array([s.high - s.low for s in free])
    start = (np.array([s.default for s in free]) - low) / span

    def f(u: np.ndarray) -> float:
        x = low + np.clip(u, 0.0, 1.0) * span
        values = {s.name: float(v) for s, v in zip(free, x, strict=True)}
        return ev({**fixed, **values}, "refine")

    ev.stop = len(ev.history) + budget
    options = {"initial_simplex": _initial_simplex(start), "xatol": XATOL, "fatol": FATOL,
               "maxfev": 100 * budget}  # fmt: skip
    try:
        with contextlib.suppress(_BudgetSpent):  # the budget's end stops the search
            minimize(f, start, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(free),
                     options=options)  # fmt: skip
    finally:
        ev.stop = ev.budget


def optimise(
    scales: Sequence[FreeScale],
    fn: ObjectiveFn,
    budget: int,
    refine: int = 2,
    on_evaluation: OnEvaluation | None = None,
) -> FitOutcome:
    """Minimise ``fn`` over the free ``scales`` with at most ``budget`` evaluations."""
    if budget < 1:
        raise ConfigError(f"budget: must be >= 1, got {budget}")
    ev = _Evaluator(scales, fn, budget, on_evaluation)
    continuous = {s.name: s.default for s in scales if not s.integer}
    screened: list[tuple[float, int, dict[str, int]]] = []
    with contextlib.suppress(_BudgetSpent):  # the budget's end stops the screen
        for order, combo in enumerate(_combinations(scales)):
            screened.append((ev({**continuous, **combo}, "screen"), order, combo))
    best_combos = [combo for _, _, combo in sorted(screened, key=lambda t: (t[0], t[1]))]
    chosen = best_combos[: max(0, refine)]
    for k, combo in enumerate(chosen):
        _refine(ev, combo, ev.left // (len(chosen) - k))
    best = min(ev.history, key=lambda e: (e.objective, e.index))
    return FitOutcome(best=best, evaluations=tuple(ev.history))

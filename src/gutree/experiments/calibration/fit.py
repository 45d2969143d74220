"""A calibration run: fit the free scales, or evaluate given ones, on the reference cell."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from gutree.domain.explore.registry import REGISTRY
from gutree.errors import ConfigError
from gutree.experiments.calibration.evaluate import (
    DEFAULT_SEED,
    DEFAULT_TRIALS,
    CandidateEvaluator,
    TrialPool,
)
from gutree.experiments.calibration.objective import FitTable
from gutree.experiments.calibration.optimise import Evaluation, OnEvaluation, optimise
from gutree.experiments.calibration.scales import (
    FITTED_WORLDS,
    FittedWorld,
    FreeScale,
    Scales,
    Value,
)
from gutree.experiments.seeds import check_root_seed
from gutree.experiments.trial import TrialFn

#: Distinct candidate worlds a fit evaluates, by default (about 50 min at 40 trials).
DEFAULT_BUDGET = 120
#: Integer-scale combinations refined by Nelder-Mead after the screen.
DEFAULT_REFINE = 2


@dataclass(frozen=True)
class CalibrationResult:
    """The outcome of ``gutree calibrate``: the scales, their fit table, the evaluations."""

    mode: str  # "fit" or "evaluate"
    trials: int
    seed: int
    budget: int | None
    scales: Scales
    table: FitTable
    evaluations: tuple[Evaluation, ...]
    decision_model: str = "paper"
    world: str = REGISTRY.default_world
    #: the objective of the world's fit (``sum-z2`` or ``count``)
    objective: str = "sum-z2"
    #: per policy, our mean orders a trial (attack + defend), reported beside the 18
    orders: Mapping[str, float] = field(default_factory=dict)
    #: per policy with a choice of readings, the one the candidate picked
    readings: Mapping[str, Mapping[str, object]] = field(default_factory=dict)


#: The world a fit is for when none is named.
DEFAULT_WORLD = FITTED_WORLDS[REGISTRY.default_world]


def check_run(trials: int, seed: int, workers: int) -> None:
    """A run's trials, root seed and workers, or a ConfigError naming the bad one."""
    if trials < 1:
        raise ConfigError(f"trials: must be >= 1, got {trials}")
    if workers < 1:
        raise ConfigError(f"workers: must be >= 1, got {workers}")
    check_root_seed(seed)


def evaluate_scales(
    values: Mapping[str, Value],
    trials: int = DEFAULT_TRIALS,
    seed: int = DEFAULT_SEED,
    workers: int = 1,
    trial_fn: TrialFn | None = None,
    scales: Sequence[FreeScale] | None = None,
    decision_model: str = "paper",
    world: FittedWorld = DEFAULT_WORLD,
) -> CalibrationResult:
    """The fit table of the given scales (no fit) in ``world``, the GUT policies reading
    their tree with ``decision_model``. The policies play the world's own readings (its
    frozen picks); only a fit chooses among ``world.readings``."""
    check_run(trials, seed, workers)
    scales = world.scales if scales is None else scales
    with TrialPool(workers, trial_fn) as pool:
        evaluator = CandidateEvaluator(pool, trials, seed, scales, decision_model, world.fields,
                                       world.objective)  # fmt: skip
        table = evaluator.table(values)
        orders = evaluator.orders_of(values)
        picks = evaluator.picks_of(values)
    point = tuple((s.name, values[s.name]) for s in scales)
    only = Evaluation(1, "evaluate", point, table.value(world.objective))
    return CalibrationResult(
        "evaluate", trials, seed, None, dict(values), table, (only,), decision_model, world.name,
        world.objective, orders, picks,
    )  # fmt: skip


def fit_scales(
    trials: int = DEFAULT_TRIALS,
    seed: int = DEFAULT_SEED,
    budget: int = DEFAULT_BUDGET,
    workers: int = 1,
    trial_fn: TrialFn | None = None,
    scales: Sequence[FreeScale] | None = None,
    on_evaluation: OnEvaluation | None = None,
    refine: int = DEFAULT_REFINE,
    decision_model: str = "paper",
    world: FittedWorld = DEFAULT_WORLD,
) -> CalibrationResult:
    """Fit the free scales jointly for the three policies (``docs/calibration.md``); the
    GUT policies read their tree with ``decision_model`` (the world is fitted under
    ``authors-code``, the model that produced the records), in ``world``."""
    check_run(trials, seed, workers)
    scales = world.scales if scales is None else scales
    if budget < 1:
        raise ConfigError(f"budget: must be >= 1, got {budget}")
    with TrialPool(workers, trial_fn) as pool:
        evaluator = CandidateEvaluator(pool, trials, seed, scales, decision_model, world.fields,
                                       world.objective, world.readings)  # fmt: skip
        outcome = optimise(scales, evaluator.objective, budget, refine, on_evaluation)
        table = evaluator.table(outcome.best.values)
        orders = evaluator.orders_of(outcome.best.values)
        picks = evaluator.picks_of(outcome.best.values)
    return CalibrationResult(
        "fit",
        trials,
        seed,
        budget,
        outcome.best.values,
        table,
        outcome.evaluations,
        decision_model,
        world.name,
        world.objective,
        orders,
        picks,
    )

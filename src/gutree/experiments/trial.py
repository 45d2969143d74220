"""The single seam between the experiments and the simulator: one spec -> one record.

:func:`run_trial_record` is a pure function of its :class:`TrialSpec`: it builds the
simulator config (with the spec's overrides), the explorer policy, the alien policy and the
information model from their registries, runs one trial with the Generator of the spec's
seed, and returns the record row: the spec's identity columns, ``won``, ``steps``, then
every metric of ``TrialResult.to_record()`` in its own order.

Tests (and only tests) can replace the trial function in a subprocess by naming an import
path ``"module:function"`` in the environment variable ``GUTREE_TRIAL_FN``; see
``docs/experiments.md``.
"""

from __future__ import annotations

import importlib
import math
import os
import time
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from gutree.domain.explore import (
    AlienPolicy,
    ExploreConfig,
    ExplorerPolicy,
    Simulator,
    run_trial,
)
from gutree.domain.explore.config import LAYOUT_FIELDS
from gutree.errors import ConfigError, GutreeError
from gutree.experiments.seeds import trial_rng
from gutree.experiments.spec import TrialSpec
from gutree.policies import make_alien_policy, make_explorer_policy

Record = dict[str, Any]
TrialFn = Callable[[TrialSpec], Record]

#: Environment variable naming a replacement trial function (tests only).
TRIAL_FN_ENV = "GUTREE_TRIAL_FN"


def _scalar(name: str, value: Any) -> bool | int | float | str:
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, bool | int | str):
        return value
    if isinstance(value, float):
        if not math.isfinite(value):
            raise GutreeError(f"trial metric {name}: not finite ({value})")
        return value
    raise GutreeError(f"trial metric {name}: not a scalar ({type(value).__name__})")


def make_record(spec: TrialSpec, metrics: Mapping[str, Any]) -> Record:
    """The record row: identity columns, ``won``, ``steps``, the other metrics, then the
    decision model the GUT policies used (``paper`` unless the cell says otherwise)."""
    for required in ("won", "steps"):
        if required not in metrics:
            raise GutreeError(f"trial metrics: missing {required!r}")
    record: Record = dict(spec.identity())
    record["won"] = bool(metrics["won"])
    record["steps"] = int(metrics["steps"])
    for name, value in metrics.items():
        if name in record:
            continue
        record[name] = _scalar(name, value)
    record["decision_model"] = spec.decision_model
    return record


def spec_config(spec: TrialSpec) -> ExploreConfig:
    """The simulator config of a spec: its overrides plus team sizes and mountains, on a
    map scaled for the teams when they outgrow the default one and no layout field is
    overridden (:meth:`ExploreConfig.for_teams`; :func:`outgrown_note` says so)."""
    values: dict[str, Any] = dict(spec.overrides)
    values["n_mountains"] = spec.mountains
    if any(field in values for field in (*LAYOUT_FIELDS, "patrol_arm")):
        return ExploreConfig.from_dict(
            {**values, "n_explorers": spec.explorers, "n_aliens": spec.aliens}
        )
    return ExploreConfig.for_teams(spec.explorers, spec.aliens, **values)


def outgrown_note(config: ExploreConfig) -> str | None:
    """The line telling that ``config``'s teams outgrew its world's map (else None)."""
    if config.layout_scale <= 1.0:
        return None
    return (f"note: {config.n_explorers} explorers vs {config.n_aliens} aliens outgrow the "
            f"default map: ExploreConfig.for_teams scales it by {config.layout_scale:.2f} "
            "with Patrol arrows of ten")  # fmt: skip


def trial_parts(spec: TrialSpec) -> tuple[ExploreConfig, ExplorerPolicy, AlienPolicy]:
    """``(config, explorer_policy, alien_policy)`` of a spec, fresh objects from the
    registries of ``gutree.policies`` (the information model is the explorer policy's)."""
    config = spec_config(spec)
    options: dict[str, Any] = {}
    if spec.decision_model != "paper":
        options["decision_model"] = spec.decision_model
    explorer_policy = make_explorer_policy(spec.policy, info=spec.info, **options)
    alien_policy = make_alien_policy(spec.alien_policy)
    return config, explorer_policy, alien_policy


def run_trial_record(spec: TrialSpec) -> Record:
    """Run one trial of the Explore domain and return its record row."""
    config, explorer_policy, alien_policy = trial_parts(spec)
    result = run_trial(config, explorer_policy, alien_policy, trial_rng(spec.seed))
    return make_record(spec, result.to_record())


#: Ticks a watched trial runs between two looks at the clock.
WATCH_TICKS = 500
Progress = Callable[[Simulator, float], None]


def run_trial_watched(spec: TrialSpec, every: float, on_progress: Progress) -> Record:
    """:func:`run_trial_record` (the same record, bit for bit), calling ``on_progress(sim,
    elapsed)`` every ``every`` seconds of wall time while the trial runs (a long trial,
    e.g. 1,000 vs 1,000, says how far it is)."""
    config, explorer_policy, alien_policy = trial_parts(spec)
    sim = Simulator(config, explorer_policy, alien_policy, trial_rng(spec.seed), trace_every=0)
    start = time.perf_counter()
    last = start
    while not sim.done:
        sim.step(WATCH_TICKS)
        now = time.perf_counter()
        if now - last >= every and not sim.done:
            on_progress(sim, now - start)
            last = now
    return make_record(spec, sim.result().to_record())


def load_trial_fn(path: str) -> TrialFn:
    """Import a trial function from ``"package.module:function"``."""
    module_name, sep, attr = path.partition(":")
    if not sep or not module_name or not attr:
        raise ConfigError(f"{TRIAL_FN_ENV}: must be 'module:function', got {path!r}")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise ConfigError(f"{TRIAL_FN_ENV}: cannot import {module_name!r}: {exc}") from exc
    fn = getattr(module, attr, None)
    if not callable(fn):
        raise ConfigError(f"{TRIAL_FN_ENV}: {path!r} is not a callable")
    return fn  # type: ignore[no-any-return]


def default_trial_fn() -> TrialFn:
    """:func:`run_trial_record`, unless ``GUTREE_TRIAL_FN`` names a test replacement."""
    path = os.environ.get(TRIAL_FN_ENV)
    return load_trial_fn(path) if path else run_trial_record

"""One candidate world on the reference cell: its trials, its fit table, its objective.

The reference cell is 25 explorers vs 25 aliens, complete information, no mountains,
self-interested aliens, played by the three policies of the authors' records
(:data:`POLICIES`). A candidate is a set of free-scale values; its trials are the specs of
the experiments layer (:mod:`gutree.experiments.spec`) with the scales' ``ExploreConfig``
fields as overrides, run by the experiments' trial function
(:func:`gutree.experiments.trial.default_trial_fn`).

**Common random numbers.** Trial ``t`` of policy ``p`` gets the seed
``trial_seed(seed, cell id of p without overrides, t)`` for every candidate, so two
candidates differ only by their scales, never by their draws.

**Workers.** :class:`TrialPool` keeps one pool of ``spawn`` worker processes for a whole
fit (one worker runs in-process). Each trial is a pure function of its spec and the
records are put back in (policy, trial) order, so the results do not depend on the number
of workers or on the order in which trials finish.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import os
from collections.abc import Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from types import TracebackType
from typing import Any

from gutree.domain.explore.config import ExploreConfig
from gutree.experiments.backends import chunked, exit_with_parent, run_chunk, stop_workers
from gutree.experiments.calibration.objective import (
    FitTable,
    Record,
    check_objective,
    fit_table,
)
from gutree.experiments.calibration.reference import load_reference, reference_records
from gutree.experiments.calibration.scales import (
    FREE_SCALES,
    FreeScale,
    Value,
    config_for,
    overrides_for,
)
from gutree.experiments.seeds import trial_seed
from gutree.experiments.spec import Cell, TrialSpec, freeze_overrides, make_spec
from gutree.experiments.trial import TrialFn, default_trial_fn

#: The policies of the authors' records, in the order of the fit table.
POLICIES: tuple[str, ...] = ("gut-fc", "qmix-greedy", "gut-nc")
#: The reference cell (docs/calibration.md).
EXPLORERS, ALIENS, ALIEN_POLICY, INFO, MOUNTAINS = 25, 25, "self", "complete", 0
#: Trials per policy of one evaluation, and the root seed of a fit, by default.
DEFAULT_TRIALS = 40
DEFAULT_SEED = 0
#: Trials per task sent to a worker.
CHUNK = 2


def reference_cell(policy: str) -> Cell:
    """The reference cell of ``policy`` (no overrides: its id keys the common seeds)."""
    return Cell("calibrate", EXPLORERS, ALIENS, policy, ALIEN_POLICY, INFO, MOUNTAINS)


def candidate_specs(
    values: Mapping[str, Value],
    trials: int,
    seed: int,
    scales: Sequence[FreeScale] = FREE_SCALES,
    policies: Sequence[str] = POLICIES,
    decision_model: str = "paper",
    world_fields: Mapping[str, Any] | None = None,
) -> list[TrialSpec]:
    """The trials of one candidate, with the common seeds, in (policy, trial) order; the
    GUT policies read their tree with ``decision_model`` (the seeds do not depend on it,
    so the two models meet the same trials) in the world of ``world_fields`` (fixed fields
    over ``ExploreConfig()``; the scales' fields on top)."""
    fields = dict(world_fields or {})
    config_for(values, ExploreConfig.from_dict(fields), scales)  # a refused candidate fails here
    overrides = freeze_overrides({**fields, **overrides_for(values, scales)})
    specs = []
    for policy in policies:
        base = reference_cell(policy)
        cell = dataclasses.replace(base, overrides=overrides, decision_model=decision_model)
        specs += [make_spec(cell, t, trial_seed(seed, base.cell_id, t)) for t in range(trials)]
    return specs


class TrialPool:
    """Runs trial specs on ``workers`` processes kept for the pool's life (a context)."""

    def __init__(self, workers: int = 1, trial_fn: TrialFn | None = None) -> None:
        self.workers = workers
        self.trial_fn = trial_fn or default_trial_fn()
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> TrialPool:
        if self.workers > 1:
            self._pool = ProcessPoolExecutor(
                max_workers=self.workers,
                mp_context=multiprocessing.get_context("spawn"),
                initializer=exit_with_parent,
                initargs=(os.getpid(),),
            )
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if self._pool is not None:
            if exc is None:
                self._pool.shutdown(wait=True)
            else:  # Ctrl-C or an error: stop the workers, their trials are not needed
                stop_workers(self._pool)
            self._pool = None

    def run(self, specs: Sequence[TrialSpec]) -> list[dict[str, Any]]:
        """The records of ``specs``, in the order of ``specs``."""
        chunks = chunked(specs, CHUNK)
        if self._pool is None:
            return [r for chunk in chunks for r in run_chunk(self.trial_fn, chunk)]
        futures = [self._pool.submit(run_chunk, self.trial_fn, chunk) for chunk in chunks]
        return [r for future in futures for r in future.result()]


def by_policy(
    records: Sequence[Record], policies: Sequence[str] = POLICIES
) -> dict[str, list[Record]]:
    """Records grouped by policy (in ``policies`` order), each group in trial order."""
    return {
        p: sorted((r for r in records if r["policy"] == p), key=lambda r: int(r["trial"]))
        for p in policies
    }


def authors_records(policies: Sequence[str] = POLICIES) -> dict[str, list[Record]]:
    """The authors' records of ``policies`` (the shipped reference file)."""
    trials = load_reference()
    return {p: list(reference_records(p, trials)) for p in policies}


def authors_orders(policies: Sequence[str] = POLICIES) -> dict[str, float]:
    """The authors' mean orders a trial per policy (:func:`mean_orders` of their records)."""
    return mean_orders(authors_records(policies))


class CandidateEvaluator:
    """The fit table of a candidate, with the common seeds, on a :class:`TrialPool`."""

    def __init__(self, pool: TrialPool, trials: int, seed: int,
                 scales: Sequence[FreeScale] = FREE_SCALES,
                 decision_model: str = "paper",
                 world_fields: Mapping[str, Any] | None = None,
                 objective: str = "sum-z2",
                 readings: Mapping[str, Sequence[Mapping[str, Any]]] | None = None,
                 ) -> None:  # fmt: skip
        self.pool, self.trials, self.seed, self.scales = pool, trials, seed, scales
        self.decision_model = decision_model
        self.objective_name = check_objective(objective)
        self.readings = {p: tuple(dict(c) for c in cs) for p, cs in (readings or {}).items()}
        #: each candidate's reading picked per policy (the policies with a choice)
        self.picks: dict[tuple[tuple[str, Value], ...], dict[str, dict[str, Any]]] = {}
        #: each candidate's mean orders a trial (attack + defend) per policy
        self.orders: dict[tuple[tuple[str, Value], ...], dict[str, float]] = {}
        self.world_fields = dict(world_fields or {})
        self.authors = authors_records()
        self.tables: dict[tuple[tuple[str, Value], ...], FitTable] = {}

    def table(self, values: Mapping[str, Value]) -> FitTable:
        """The candidate's fit table (its trials run once, then remembered)."""
        key = tuple((s.name, values[s.name]) for s in self.scales)
        if key not in self.tables:
            grouped, picks = self._play(values)
            self.tables[key] = fit_table(grouped, self.authors)
            self.orders[key] = mean_orders(grouped)
            self.picks[key] = picks
        return self.tables[key]

    def _play(self, values: Mapping[str, Value]) -> tuple[dict[str, list[Record]],
                                                          dict[str, dict[str, Any]]]:  # fmt: skip
        """Every policy's trials under each of its readings (one batch for the pool), and
        per policy the records of the reading of least objective on its own statistics."""
        runs: list[tuple[str, dict[str, Any], int, int]] = []
        specs: list[TrialSpec] = []
        for policy in POLICIES:
            for choice in self.readings.get(policy) or ({},):
                fields = {**self.world_fields, **choice}
                batch = candidate_specs(values, self.trials, self.seed, self.scales, (policy,),
                                        self.decision_model, fields)  # fmt: skip
                runs.append((policy, choice, len(specs), len(specs) + len(batch)))
                specs += batch
        records = self.pool.run(specs)
        grouped: dict[str, list[Record]] = {}
        picks: dict[str, dict[str, Any]] = {}
        best: dict[str, float] = {}
        for policy, choice, lo, hi in runs:
            rows = by_policy(records[lo:hi], (policy,))
            score = fit_table(rows, {policy: self.authors[policy]}).value(self.objective_name)
            if policy not in best or score < best[policy]:
                best[policy], grouped[policy] = score, rows[policy]
                if policy in self.readings:
                    picks[policy] = dict(choice)
        return {p: grouped[p] for p in POLICIES}, picks

    def picks_of(self, values: Mapping[str, Value]) -> dict[str, dict[str, Any]]:
        """The readings the candidate picked per policy (run by :meth:`table`)."""
        self.table(values)
        return self.picks[tuple((s.name, values[s.name]) for s in self.scales)]

    def orders_of(self, values: Mapping[str, Value]) -> dict[str, float]:
        """The candidate's mean orders a trial per policy (run by :meth:`table`)."""
        self.table(values)
        return self.orders[tuple((s.name, values[s.name]) for s in self.scales)]

    def objective(self, values: Mapping[str, Value]) -> float:
        """The objective of a candidate (what the optimiser minimises): the world's
        (``sum-z2`` or ``count``, :mod:`.objective`)."""
        return self.table(values).value(self.objective_name)


def mean_orders(records: Mapping[str, Sequence[Record]]) -> dict[str, float]:
    """Per policy, the mean over its trials of the orders a trial gives (attack + defend
    orders: the counts of the authors' records, reported beside the 18 statistics)."""
    out = {}
    for policy, rows in records.items():
        counts = [
            float(r["attack_orders"]) + float(r["defend_orders"])
            for r in rows
            if r.get("attack_orders") is not None and r.get("defend_orders") is not None
        ]
        out[policy] = sum(counts) / len(counts) if counts else float("nan")
    return out

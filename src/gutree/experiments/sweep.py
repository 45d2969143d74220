"""``gutree sweep``: any grid of cells, with the same records, tables, resume and backends."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from gutree.experiments.analysis import analyse
from gutree.experiments.backends import Backend, LocalBackend
from gutree.experiments.reproduce import RunResult
from gutree.experiments.runner import run_specs
from gutree.experiments.seeds import check_root_seed
from gutree.experiments.spec import Cell, expand_specs
from gutree.experiments.trial import TrialFn


def sweep(
    cells: Sequence[Cell],
    out_dir: Path,
    trials: int,
    seed: int,
    backend: Backend | None = None,
    trial_fn: TrialFn | None = None,
    progress: bool = True,
) -> RunResult:
    """Run (or resume) the cells and write records, the cell table, figures and reports."""
    check_root_seed(seed)
    specs = expand_specs(cells, trials, seed)
    manifest = {
        "kind": "sweep",
        "root_seed": seed,
        "trials": trials,
        "cells": [c.cell_id for c in cells],
    }
    records, stats = run_specs(
        specs, out_dir, backend or LocalBackend(), manifest, trial_fn, progress
    )
    files = analyse(records, out_dir, seed, kind="sweep", stats=stats)
    return RunResult(out_dir, stats, tuple(files))

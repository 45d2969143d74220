"""``gutree sweep``: any grid of cells, with the same records, tables, resume and backends."""

from __future__ import annotations

import contextlib
import hashlib
import json
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gutree.experiments.analysis import analyse
from gutree.experiments.backends import Backend, LocalBackend
from gutree.experiments.runner import RunStats, run_specs
from gutree.experiments.seeds import check_root_seed
from gutree.experiments.spec import Cell, expand_specs, make_spec
from gutree.experiments.store import CSV_NAME, LOG_NAME, MANIFEST_NAME, PARQUET_NAME, RunLock
from gutree.experiments.trial import (
    TrialFn,
    default_trial_fn,
    outgrown_note,
    run_trial_record,
    spec_config,
)


@dataclass(frozen=True)
class RunResult:
    """Where the outputs went and what the run did.

    ``files`` are every file the run wrote: ``run.json``, the records (``trials.jsonl``,
    ``trials.parquet``, ``trials.csv``), tables, figures and reports. ``seconds`` is the
    wall time of the whole call (trials and outputs).
    """

    out_dir: Path
    stats: RunStats
    files: tuple[Path, ...]
    kind: str = "sweep"
    cells: tuple[str, ...] = ()
    trials: int = 0
    seconds: float = 0.0


def world_fingerprint(configs: Sequence[Mapping[str, Any]]) -> str:
    """sha256 of the cells' simulator configs: a run resumed on another world (e.g. after
    the defaults changed) is another run (``store.run_difference``)."""
    text = json.dumps(list(configs), sort_keys=True, default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def sweep(
    cells: Sequence[Cell],
    out_dir: Path,
    trials: int,
    seed: int,
    backend: Backend | None = None,
    trial_fn: TrialFn | None = None,
    progress: bool = True,
    kind: str = "sweep",
    force: bool = False,
) -> RunResult:
    """Run (or resume) the cells and write records, tables, figures and reports.

    ``kind`` is ``"sweep"`` (the cell table) or ``"reproduce"`` (also the paper's tables,
    figures and claims: :func:`gutree.experiments.reproduce.reproduce`). Every cell's
    simulator config is validated before any trial runs. ``out_dir`` holding another run
    is an error unless ``force`` (:meth:`gutree.experiments.store.TrialStore.open`); a
    directory another run is writing is refused (:class:`~gutree.experiments.store.RunLock`).
    """
    start = time.perf_counter()
    check_root_seed(seed)
    specs = expand_specs(cells, trials, seed)
    notes = []
    worlds = []
    for cell in cells:  # a bad cell fails here, not after the cells before it have run
        config = spec_config(make_spec(cell, 0, seed))
        worlds.append(config.to_dict())
        note = outgrown_note(config)
        if note is not None and note not in notes:
            notes.append(note)
    for note in notes:
        print(note, file=sys.stderr)
    manifest = {
        "kind": kind,
        "root_seed": seed,
        "trials": trials,
        "cells": [c.cell_id for c in cells],
        "worlds": world_fingerprint(worlds),
    }
    runner = backend or LocalBackend()
    # one writer per run directory; a local pool's workers serve the trials and the replays
    kept = runner.kept() if isinstance(runner, LocalBackend) else contextlib.nullcontext()
    with RunLock(out_dir), kept:
        records, stats = run_specs(specs, out_dir, runner, manifest, trial_fn, progress, force)
        files = [out_dir / name for name in (MANIFEST_NAME, LOG_NAME, PARQUET_NAME, CSV_NAME)]
        real = (trial_fn or default_trial_fn()) is run_trial_record  # replays: of real trials
        pages = runner if isinstance(runner, LocalBackend) else None  # files written here
        files += analyse(records, out_dir, seed, kind, stats, replays=real, backend=pages)
    ids = tuple(c.cell_id for c in cells)
    seconds = time.perf_counter() - start
    return RunResult(out_dir, stats, tuple(files), kind, ids, trials, seconds)

"""``gutree reproduce``: the paper's cells, records, tables, figures, claims and reports."""

from __future__ import annotations

import datetime as _dt
from pathlib import Path

from gutree.experiments.backends import Backend
from gutree.experiments.grids import paper_cells
from gutree.experiments.seeds import check_root_seed
from gutree.experiments.spec import Scalar, freeze_overrides
from gutree.experiments.sweep import RunResult, sweep
from gutree.experiments.trial import TrialFn

#: Trials per cell by default: a Wilson 95% interval of at most about +-10 points.
DEFAULT_TRIALS = 100
#: Trials per cell of ``--quick`` (a smoke run of every cell).
QUICK_TRIALS = 2
DEFAULT_SEED = 20230101


def default_out_dir(prefix: str = "results") -> Path:
    """``results/<UTC timestamp>/``."""
    return Path(prefix) / _dt.datetime.now(_dt.UTC).strftime("%Y%m%d-%H%M%S")


def reproduce(
    out_dir: Path,
    trials: int = DEFAULT_TRIALS,
    seed: int = DEFAULT_SEED,
    backend: Backend | None = None,
    trial_fn: TrialFn | None = None,
    progress: bool = True,
    overrides: dict[str, Scalar] | None = None,
    include_learned: bool = True,
    force: bool = False,
) -> RunResult:
    """Run (or resume) every paper cell and write records, tables, figures and reports.

    ``force`` replaces another run held by ``out_dir`` (see :func:`sweep`)."""
    check_root_seed(seed)
    frozen = freeze_overrides(overrides)
    cells = paper_cells(include_learned)
    if frozen:
        from dataclasses import replace

        cells = [replace(c, overrides=frozen) for c in cells]
    return sweep(
        cells, out_dir, trials, seed, backend, trial_fn, progress, kind="reproduce", force=force
    )

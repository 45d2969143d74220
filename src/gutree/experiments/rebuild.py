"""``gutree report DIR``: tables, figures and reports rebuilt from the records a run
directory holds, also while or after a run that did not finish.

The source is the durable log ``trials.jsonl`` (complete lines only; a torn last line is
ignored, the directory is not repaired), restricted to the run's cells and trials as
``run.json`` names them, so the outputs are those the run itself writes when it ends,
for the trials stored so far. ``trials.parquet`` and ``trials.csv`` are rewritten too.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from gutree.errors import ConfigError
from gutree.experiments.analysis import analyse
from gutree.experiments.backends import LocalBackend
from gutree.experiments.runinfo import read_run_json
from gutree.experiments.store import LOG_NAME, read_log, record_key, sort_records, write_tables
from gutree.experiments.trial import Record, default_trial_fn, run_trial_record

KINDS = ("reproduce", "sweep")


def run_of(out_dir: Path) -> dict[str, Any]:
    """The ``run.json`` of a run directory; a one-line ConfigError naming DIR otherwise."""
    if not out_dir.is_dir():
        raise ConfigError(f"DIR: {out_dir} is not a directory")
    run = read_run_json(out_dir)
    if run is None:
        raise ConfigError(f"DIR: {out_dir} holds no run.json (not a gutree run directory)")
    return run


def stored_records(out_dir: Path, run: dict[str, Any]) -> list[Record]:
    """The log's records of the run's cells and trials, sorted by ``(cell, trial)``."""
    cells = set(run.get("cells") or [])
    trials = run.get("trials")
    seen: dict[tuple[str, int], Record] = {}
    for record in read_log(out_dir / LOG_NAME):
        cell, trial = record_key(record)
        if cells and cell not in cells:
            continue
        if isinstance(trials, int) and trial >= trials:
            continue
        seen.setdefault((cell, trial), record)
    return sort_records(seen.values())


def rebuild_report(out_dir: Path | str) -> tuple[list[Path], int, int]:
    """Rewrite the records tables, ``tables/``, ``figures/`` and both reports of ``out_dir``.

    Returns the paths written, the trials stored and the trials the run asks for.
    """
    out_dir = Path(out_dir)
    run = run_of(out_dir)
    records = stored_records(out_dir, run)
    if not records:
        raise ConfigError(f"DIR: {out_dir} holds no finished trial yet ({LOG_NAME} is empty)")
    kind = run.get("kind") if run.get("kind") in KINDS else "sweep"
    seed = run.get("root_seed")
    if not isinstance(seed, int):
        raise ConfigError(f"DIR: {out_dir}/run.json has no integer root_seed")
    files = list(write_tables(out_dir, records))
    real = default_trial_fn() is run_trial_record  # replays are of the real simulator's trials
    files += analyse(records, out_dir, seed, str(kind), replays=real, backend=LocalBackend())
    expected = len(run.get("cells") or []) * int(run.get("trials") or 0)
    return files, len(records), expected

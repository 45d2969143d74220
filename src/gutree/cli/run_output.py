"""What ``sweep`` and ``reproduce`` print when they end: two lines, or with ``--json`` one
JSON summary of the run on stdout (progress stays on stderr)."""

from __future__ import annotations

import json
from typing import Any

import typer

from gutree.experiments.sweep import RunResult


def run_summary(result: RunResult) -> dict[str, Any]:
    """The JSON summary: cells, trials, wall time and every path written."""
    stats = result.stats
    return {
        "kind": result.kind,
        "out_dir": str(result.out_dir),
        "cells": list(result.cells),
        "trials_per_cell": result.trials,
        "trials": {
            "total": stats.total,
            "done": stats.skipped + stats.ran,
            "ran": stats.ran,
            "skipped": stats.skipped,
        },
        "trials_per_second": round(stats.rate, 3),
        "trial_seconds": round(stats.seconds, 3),
        "wall_time_s": round(result.seconds, 3),
        "files": [str(p) for p in result.files],
    }


def print_result(result: RunResult, as_json: bool) -> None:
    """Print the run's end: the JSON summary, or the stats line and the output folder."""
    if as_json:
        typer.echo(json.dumps(run_summary(result), indent=2))
        return
    typer.echo(result.stats.line())
    typer.echo(f"outputs in {result.out_dir}")

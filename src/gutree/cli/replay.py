"""``gutree replay DIR --cell CELL --trial K [--render out.gif] [--html out.html]``: re-run
one stored trial from its recorded seed and config, check that the new record equals the
stored one, and write its replay (GIF / MP4) or its replay page.

Two trials on one page: ``--cell`` or ``--trial`` given twice (``--cell A --cell B
--trial 3``: trial 3 of both cells; ``--cell A --trial 1 --trial 2``: two trials of A).
``gutree replay TRACE.npz --html out.html`` draws the page of a trace file written by
``gutree simulate --trace`` (no trial is run).
"""

from __future__ import annotations

import os
from pathlib import Path

import typer

from gutree.cli.trial_outputs import TrialOutputs
from gutree.errors import ConfigError
from gutree.experiments.replay import (
    ReplayMismatch,
    Traced,
    check_same,
    load_traced,
    traced_trial,
)
from gutree.experiments.replay import stored_trial as find_stored
from gutree.experiments.spec import TrialSpec
from gutree.experiments.trial import TRIAL_FN_ENV, Record, default_trial_fn


def _pairs(cells: list[str], trials: list[int]) -> list[tuple[str, int]]:
    """The (cell, trial) pairs of the flags: one, or two (a flag given once applies to
    both)."""
    if not cells:
        raise ConfigError("--cell: required (a cell id, as in the records' cell column)")
    if not trials:
        raise ConfigError("--trial: required (a trial index within the cell)")
    n = max(len(cells), len(trials))
    for flag, values in (("--cell", cells), ("--trial", trials)):
        if len(values) not in (1, n) or len(values) > 2:
            raise ConfigError(f"{flag}: give it once, or twice for two trials side by side "
                              f"(got {len(values)} with {n} trials)")  # fmt: skip
    for t in trials:
        if t < 0:
            raise ConfigError(f"--trial: must be >= 0, got {t}")
    cs = cells * n if len(cells) == 1 else cells
    ts = trials * n if len(trials) == 1 else trials
    return list(zip(cs, ts, strict=True))


def _trace_file(path: Path, cells: list[str], trials: list[int], outputs: TrialOutputs) -> None:
    if cells or trials:
        raise ConfigError(f"--cell, --trial: {path} is a trace file (its trial is in it)")
    if outputs.html is None or outputs.render is not None or outputs.trace is not None:
        raise ConfigError("--html: a trace file gives a page (--html), nothing else")
    traced = load_traced(path)
    typer.echo(f"{outputs.write([traced])[0]}")


def _replay(spec: TrialSpec, stored: Record, outputs: TrialOutputs) -> Traced | None:
    """Check the trial against its record; the traced run if files are asked for."""
    what = f"trial {spec.trial} of {spec.cell} (seed {spec.seed})"
    real = not os.environ.get(TRIAL_FN_ENV)
    if not (outputs.any and real):  # a test's trial function, or no file: the record alone
        check_same(stored, default_trial_fn()(spec), what)
    if not outputs.any:
        return None
    traced = traced_trial(spec, outputs.trace_every)
    if real:  # the traced run is the trial itself
        check_same(stored, traced.record, what)
    return traced


def register(app: typer.Typer) -> None:
    """Add the ``replay`` command to ``app``."""

    @app.command("replay")
    def replay_command(
        directory: Path = typer.Argument(
            ..., metavar="DIR", help="A run directory (--out), or a trace file (.npz)."
        ),
        cell: list[str] = typer.Option(
            [], "--cell", help="Cell id, as in the records' cell column (twice: two trials)."
        ),
        trial: list[int] = typer.Option(
            [], "--trial", help="Trial index within the cell (twice: two trials)."
        ),
        render: Path | None = typer.Option(None, "--render", help="Write a replay (.gif/.mp4)."),
        html: Path | None = typer.Option(
            None, "--html", help="Write the interactive replay page (.html, docs/render.md)."
        ),
    ) -> None:
        """Re-run one stored trial (or two) and check it against its stored record."""
        if directory.suffix.lower() == ".npz" and directory.is_file():
            outputs = TrialOutputs.checked(render, html, None)
            _trace_file(directory, cell, trial, outputs)
            return
        pairs = _pairs(cell, trial)
        outputs = TrialOutputs.checked(render, html, None, len(pairs))
        found = [find_stored(directory, c, t) for c, t in pairs]  # every one before any work
        traced = []
        try:
            for spec, stored in found:
                one = _replay(spec, stored, outputs)
                if one is not None:
                    traced.append(one)
        except ReplayMismatch as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(1) from exc
        lines = outputs.write(traced) if outputs.any else []
        for spec, _ in found:
            what = f"trial {spec.trial} of {spec.cell} (seed {spec.seed})"
            typer.echo(f"{what}: the new record equals the stored one")
        for line in lines:
            typer.echo(line)

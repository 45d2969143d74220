"""``gutree replay DIR --cell CELL --trial K [--render out.gif]``: re-run one stored trial
from its recorded seed and config, check that the new record equals the stored one, and
write its replay."""

from __future__ import annotations

import os
from pathlib import Path

import typer

from gutree.errors import ConfigError
from gutree.experiments.replay import ReplayMismatch, check_replay_path, check_same, replay_trial
from gutree.experiments.replay import stored_trial as find_stored
from gutree.experiments.trial import TRIAL_FN_ENV, default_trial_fn


def _check_render(path: Path) -> None:
    check_replay_path(path)
    if not path.parent.is_dir():
        raise ConfigError(f"--render: directory {path.parent} does not exist")


def register(app: typer.Typer) -> None:
    """Add the ``replay`` command to ``app``."""

    @app.command("replay")
    def replay_command(
        directory: Path = typer.Argument(..., metavar="DIR", help="A run directory (--out)."),
        cell: str = typer.Option(..., "--cell", help="Cell id, as in the records' cell column."),
        trial: int = typer.Option(..., "--trial", min=0, help="Trial index within the cell."),
        render: Path | None = typer.Option(None, "--render", help="Write a replay (.gif/.mp4)."),
    ) -> None:
        """Re-run one stored trial and check it against its stored record."""
        if render is not None:
            _check_render(render)
        spec, stored = find_stored(directory, cell, trial)
        what = f"trial {trial} of {cell} (seed {spec.seed})"
        try:
            check_same(stored, default_trial_fn()(spec), what)
            if render is not None:
                written, traced = replay_trial(spec, render)
                if not os.environ.get(TRIAL_FN_ENV):  # the real trial function ran
                    check_same(stored, traced, f"the rendered {what}")
        except ReplayMismatch as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(1) from exc
        typer.echo(f"{what}: the new record equals the stored one")
        if render is not None:
            typer.echo(f"replay written to {written}")

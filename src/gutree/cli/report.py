"""``gutree report DIR``: rebuild tables, figures, report.md and report.html from the
records a run directory holds (also a partial run)."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from gutree.experiments.rebuild import rebuild_report


def register(app: typer.Typer) -> None:
    """Add the ``report`` command to ``app``."""

    @app.command("report")
    def report_command(
        directory: Path = typer.Argument(..., metavar="DIR", help="A run directory (--out)."),
        as_json: bool = typer.Option(False, "--json", help="Print a JSON summary on stdout."),
    ) -> None:
        """Rebuild the tables, figures and reports of DIR from its stored records."""
        files, stored, expected = rebuild_report(directory)
        if as_json:
            summary = {
                "out_dir": str(directory),
                "trials_stored": stored,
                "trials_expected": expected,
                "partial": stored < expected,
                "files": [str(f) for f in files],
            }
            typer.echo(json.dumps(summary, indent=2))
            return
        partial = " (partial run)" if stored < expected else ""
        typer.echo(f"report of {stored}/{expected} trials{partial}: {directory / 'report.md'}")

"""``gutree landscape --out DIR``: the Explore GUT's decision landscape (docs/landscape.md).

Writes ``landscape.csv`` (every decision of the grid), ``sensitivity.csv`` and
``landscape.md`` (which level responds to which factor, per utility sign, ability model
and rule) and ``landscape_map.png`` / ``landscape_greedy.png``. ``--json`` prints the
file list and the sensitivity table as JSON.
"""

from __future__ import annotations

import json
from pathlib import Path

import typer

from gutree.cli.decide import load_needs_config
from gutree.cli.paths import check_out_dir


def run_landscape(out: Path, as_json: bool, config: Path | None) -> str:
    """The text ``gutree landscape`` prints."""
    from gutree.domain.explore.gut.landscape import write_landscape

    check_out_dir("--out", out)
    result = write_landscape(out, load_needs_config(config))
    if as_json:
        return json.dumps(result, indent=2)
    return f"{result['rows']} decisions; wrote " + ", ".join(result["files"])


def register(app: typer.Typer) -> None:
    """Add the ``landscape`` command to ``app``."""

    @app.command("landscape")
    def landscape(
        out: Path = typer.Option(..., "--out", help="Output directory."),
        as_json: bool = typer.Option(False, "--json", help="Print JSON."),
        config: Path | None = typer.Option(None, "--config", help="Base NeedsConfig file."),
    ) -> None:
        """Table and figure of the Explore GUT's decisions over a grid of states."""
        typer.echo(run_landscape(out, as_json, config))

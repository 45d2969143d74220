"""``gutree policies``: every explorer policy, alien policy and information model the CLI
accepts, and where each comes from (gutree itself, an installed package's entry point, or
a run-time registration), with any entry point that cannot be used and why."""

from __future__ import annotations

import dataclasses
import json

import typer

from gutree.policies.registry import Origin, origins

#: Section headings, by registry kind.
HEADINGS = {
    "explorer policy": "explorer policies (--policy, --policies)",
    "alien policy": "alien policies (--alien-policy)",
    "info model": "information models (--info)",
}


def format_origins(rows: list[Origin]) -> str:
    """The table ``gutree policies`` prints: one section a registry, one line a name."""
    width = max(len(o.name) for o in rows)
    lines: list[str] = []
    for kind, heading in HEADINGS.items():
        lines += ([""] if lines else []) + [heading]
        for o in (o for o in rows if o.kind == kind):
            where = f"{o.source}, {o.where}"
            problem = f"  [unusable: {o.problem}]" if o.problem else ""
            lines.append(f"  {o.name:<{width}}  {where}{problem}")
    return "\n".join(lines)


def run_policies(as_json: bool) -> str:
    """The text ``gutree policies`` prints."""
    rows = origins()
    if as_json:
        return json.dumps([dataclasses.asdict(o) for o in rows], indent=2)
    return format_origins(rows)


def register(app: typer.Typer) -> None:
    """Add the ``policies`` command to ``app``."""

    @app.command("policies")
    def policies(
        as_json: bool = typer.Option(False, "--json", help="Print JSON."),
    ) -> None:
        """List the installed policies and information models, and where each comes from."""
        typer.echo(run_policies(as_json))

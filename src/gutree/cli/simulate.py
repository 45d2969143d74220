"""``gutree simulate``: one trial, printed as a record row (``--json``) or as lines."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from gutree.cli.config_file import SIMULATE, load_config, pick
from gutree.cli.paths import check_out_file
from gutree.experiments.names import check_names
from gutree.experiments.replay import check_replay_path, render_replay
from gutree.experiments.seeds import check_root_seed
from gutree.experiments.spec import Cell, TrialSpec, freeze_overrides, make_spec
from gutree.experiments.trial import default_trial_fn
from gutree.limits import ALIENS, EXPLORERS


def simulate_spec(
    explorers: int,
    aliens: int,
    policy: str,
    alien_policy: str,
    info: str,
    mountains: int,
    seed: int,
    overrides: dict[str, bool | int | float | str] | None = None,
) -> TrialSpec:
    """The spec of a single trial; its seed is ``seed`` itself (not derived)."""
    check_root_seed(seed)
    check_names("policy", [policy])
    check_names("alien_policy", [alien_policy])
    check_names("info", [info])
    cell = Cell(
        "simulate",
        explorers,
        aliens,
        policy,
        alien_policy,
        info,
        mountains,
        freeze_overrides(overrides),
    )
    return make_spec(cell, 0, seed)


def register(app: typer.Typer) -> None:
    """Add the ``simulate`` command to ``app``."""

    @app.command("simulate")
    def simulate_command(
        explorers: int | None = typer.Option(None, "--explorers", help="Explorers (default 25)."),
        aliens: int | None = typer.Option(None, "--aliens", help="Aliens (default 25)."),
        policy: str | None = typer.Option(None, "--policy", help="Explorer policy (gut-fc)."),
        alien_policy: str | None = typer.Option(None, "--alien-policy", help="Aliens (self)."),
        info: str | None = typer.Option(None, "--info", help="Information model (complete)."),
        mountains: int | None = typer.Option(None, "--mountains", help="Mountains (default 0)."),
        seed: int | None = typer.Option(None, "--seed", help="The trial's seed (default 0)."),
        config: Path | None = typer.Option(None, "--config", help="YAML or TOML config file."),
        as_json: bool = typer.Option(False, "--json", help="Print one JSON object (a record row)."),
        render: Path | None = typer.Option(None, "--render", help="Write a replay (.gif/.mp4)."),
    ) -> None:
        """Run one trial and print its result."""
        cfg = load_config(config, SIMULATE)
        if explorers is not None:
            EXPLORERS.check("--explorers", explorers)
        if aliens is not None:
            ALIENS.check("--aliens", aliens)
        spec = simulate_spec(
            explorers=pick(explorers, cfg, "explorers", 25),
            aliens=pick(aliens, cfg, "aliens", 25),
            policy=pick(policy, cfg, "policy", "gut-fc"),
            alien_policy=pick(alien_policy, cfg, "alien_policy", "self"),
            info=pick(info, cfg, "info", "complete"),
            mountains=pick(mountains, cfg, "mountains", 0),
            seed=pick(seed, cfg, "seed", 0),
            overrides=cfg.get("explore"),
        )
        if render is not None:
            check_replay_path(render)
            check_out_file("--render", render)
        record = default_trial_fn()(spec)
        if as_json:
            typer.echo(json.dumps(record))
        else:
            width = max(len(k) for k in record)
            for key, value in record.items():
                typer.echo(f"{key:<{width}}  {value}")
        if render is not None:  # after the record is printed: a late failure loses nothing
            render_replay(spec, render)
            if not as_json:
                typer.echo(f"replay written to {render}")

"""``gutree simulate``: one trial, printed as a record row (``--json``) or as lines."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import typer

from gutree.cli.config_file import SIMULATE, load_config, pick
from gutree.cli.paths import check_out_file
from gutree.domain.explore import Simulator
from gutree.experiments.names import allowed, check_names
from gutree.experiments.replay import check_replay_path, render_replay
from gutree.experiments.seeds import check_root_seed
from gutree.experiments.spec import Cell, TrialSpec, freeze_overrides, make_spec
from gutree.experiments.trial import (
    default_trial_fn,
    outgrown_note,
    run_trial_record,
    run_trial_watched,
    spec_config,
)
from gutree.limits import ALIENS, EXPLORERS

#: Seconds between two progress lines of a long trial (on stderr; none for a short one).
PROGRESS_EVERY = 10.0

#: The value of each flag left out (and absent from the config file).
DEFAULTS: dict[str, int | str] = {
    "explorers": 25,
    "aliens": 25,
    "policy": "gut-fc",
    "alien_policy": "self",
    "info": "complete",
    "mountains": 0,
    "seed": 0,
}


def _names(kind: str) -> str:
    return ", ".join(allowed(kind))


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


def _progress(sim: Simulator, elapsed: float) -> None:
    s, c = sim.state, sim.config
    n_e = c.n_explorers
    typer.echo(
        f"simulate: tick {sim.tick:,} of at most {c.step_limit:,}, explorers alive "
        f"{int(s.alive[:n_e].sum())}/{n_e}, aliens alive {int(s.alive[n_e:].sum())}/"
        f"{c.n_aliens}, {elapsed:.0f} s",
        err=True,
    )


def _run(spec: TrialSpec) -> dict[str, Any]:
    """The trial's record; a long trial prints a progress line every PROGRESS_EVERY s."""
    trial_fn = default_trial_fn()
    if trial_fn is not run_trial_record:  # a test's replacement trial function
        return trial_fn(spec)
    return run_trial_watched(spec, PROGRESS_EVERY, _progress)


def _option(name: str, help_text: str) -> Any:
    """A flag whose default is shown from :data:`DEFAULTS` (applied after the config file)."""
    flag = "--" + name.replace("_", "-")
    return typer.Option(None, flag, help=help_text, show_default=str(DEFAULTS[name]))


def register(app: typer.Typer) -> None:
    """Add the ``simulate`` command to ``app``."""

    @app.command("simulate")
    def simulate_command(
        explorers: int | None = _option("explorers", "Explorers."),
        aliens: int | None = _option("aliens", "Aliens."),
        policy: str | None = _option("policy", f"Explorer policy: {_names('policy')}."),
        alien_policy: str | None = _option(
            "alien_policy", f"Alien policy: {_names('alien_policy')}."
        ),
        info: str | None = _option("info", f"Information model: {_names('info')}."),
        mountains: int | None = _option("mountains", "Mountains."),
        seed: int | None = _option("seed", "The trial's seed."),
        config: Path | None = typer.Option(None, "--config", help="YAML or TOML config file."),
        as_json: bool = typer.Option(False, "--json", help="Print one JSON object (a record row)."),
        render: Path | None = typer.Option(None, "--render", help="Write a replay (.gif/.mp4)."),
    ) -> None:
        """Run one trial and print its result.

        No flag is required: a flag overrides the --config file, which overrides the default.
        """
        cfg = load_config(config, SIMULATE)
        if explorers is not None:
            EXPLORERS.check("--explorers", explorers)
        if aliens is not None:
            ALIENS.check("--aliens", aliens)
        spec = simulate_spec(
            explorers=pick(explorers, cfg, "explorers", int(DEFAULTS["explorers"])),
            aliens=pick(aliens, cfg, "aliens", int(DEFAULTS["aliens"])),
            policy=pick(policy, cfg, "policy", str(DEFAULTS["policy"])),
            alien_policy=pick(alien_policy, cfg, "alien_policy", str(DEFAULTS["alien_policy"])),
            info=pick(info, cfg, "info", str(DEFAULTS["info"])),
            mountains=pick(mountains, cfg, "mountains", int(DEFAULTS["mountains"])),
            seed=pick(seed, cfg, "seed", int(DEFAULTS["seed"])),
            overrides=cfg.get("explore"),
        )
        note = outgrown_note(spec_config(spec))
        if note is not None:
            typer.echo(note, err=True)
        if render is not None:
            check_replay_path(render)
            check_out_file("--render", render)
        record = _run(spec)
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

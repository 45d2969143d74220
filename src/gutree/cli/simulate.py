"""``gutree simulate``: one trial, printed as a record row (``--json``) or as lines; with
``--render`` / ``--html`` / ``--trace`` its GIF, its replay page, its trace file
(``gutree.cli.trial_outputs``); ``--versus`` adds a second trial to the page, on the
same clock (another policy on the same seed, another world, ...)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import typer

from gutree.cli.config_file import SIMULATE, load_config, pick
from gutree.cli.trial_outputs import TrialOutputs
from gutree.domain.explore import Simulator
from gutree.domain.explore.config import WORLDS, ExploreConfig
from gutree.errors import ConfigError, GutreeError
from gutree.experiments.names import allowed, check_names
from gutree.experiments.replay import Traced, traced_trial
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


#: The keys ``--versus`` takes besides the config fields: the flags of a trial.
VERSUS_FLAGS = ("explorers", "aliens", "policy", "alien_policy", "info", "mountains", "seed")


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


def _config_value(key: str, text: str) -> bool | int | float | str:
    """``text`` as the type of the ExploreConfig field ``key``."""
    default = ExploreConfig.__dataclass_fields__[key].default
    try:
        if isinstance(default, bool):
            if text.lower() not in ("true", "false"):
                raise ValueError(text)
            return text.lower() == "true"
        if isinstance(default, int):
            return int(text)
        if isinstance(default, float):
            return float(text)
    except ValueError:
        raise ConfigError(f"--versus: {key}={text!r} is not a {type(default).__name__}") from None
    return text


def parse_versus(text: str) -> dict[str, str]:
    """``KEY=VALUE[,KEY=VALUE...]`` as a dict (keys checked by :func:`versus_spec`)."""
    out: dict[str, str] = {}
    for part in text.split(","):
        key, sep, value = part.strip().partition("=")
        key = key.strip().replace("-", "_")
        if not sep or not key or not value.strip():
            raise ConfigError(f"--versus: expected KEY=VALUE[,KEY=VALUE...], got {text!r}")
        out[key] = value.strip()
    return out


def versus_spec(spec: TrialSpec, text: str) -> TrialSpec:
    """The second trial of ``--versus``: ``spec`` with the given changes (a trial's flag,
    ``world`` = a declared world's name, or an ExploreConfig field)."""
    changes = parse_versus(text)
    values: dict[str, Any] = {k: getattr(spec, k) for k in VERSUS_FLAGS}
    overrides: dict[str, Any] = dict(spec.overrides)
    fields = ExploreConfig.__dataclass_fields__
    for key, value in changes.items():
        if key in ("explorers", "aliens", "mountains", "seed"):
            try:
                values[key] = int(value)
            except ValueError:
                raise ConfigError(f"--versus: {key} must be an integer, got {value!r}") from None
        elif key in VERSUS_FLAGS:
            values[key] = value
        elif key == "world":
            if value not in WORLDS:
                raise ConfigError(f"--versus: world must be one of {', '.join(WORLDS)}, got "
                                  f"{value!r}")  # fmt: skip
            overrides["world"] = value
        elif key in fields and key not in ("n_explorers", "n_aliens", "n_mountains"):
            overrides[key] = _config_value(key, value)
        else:
            raise ConfigError(f"--versus: unknown key {key!r}; allowed: {', '.join(VERSUS_FLAGS)}, "
                              "world, or an ExploreConfig field")  # fmt: skip
    if values["explorers"] != spec.explorers:
        EXPLORERS.check("--versus explorers", values["explorers"])
    if values["aliens"] != spec.aliens:
        ALIENS.check("--versus aliens", values["aliens"])
    other = simulate_spec(overrides=overrides, **values)
    spec_config(other)  # a bad world fails here, before any work
    return other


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
        html: Path | None = typer.Option(
            None, "--html", help="Write the interactive replay page (.html, docs/render.md)."
        ),
        trace: Path | None = typer.Option(
            None, "--trace", help="Write the trace (.npz; gutree replay TRACE --html)."
        ),
        versus: str | None = typer.Option(
            None,
            "--versus",
            help="A second trial for the --html page, on the same clock: this one with "
            "KEY=VALUE changes, e.g. policy=gut-nc or world=explore_v0.",
        ),
    ) -> None:
        """Run one trial and print its result.

        No flag is required: a flag overrides the --config file, which overrides the default.
        Files (--render, --html, --trace) are written before the result is printed.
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
        specs = [spec] if versus is None else [spec, versus_spec(spec, versus)]
        outputs = TrialOutputs.checked(render, html, trace, len(specs))
        for s in specs:
            note = outgrown_note(spec_config(s))
            if note is not None:
                typer.echo(note, err=True)
        failure: Exception | None = None
        lines: list[str] = []
        if outputs.any:  # one traced run: the record, then the files, before any print
            traced: list[Traced] = [
                traced_trial(s, outputs.trace_every, _progress, PROGRESS_EVERY) for s in specs
            ]
            records = [t.record for t in traced]
            try:
                lines = outputs.write(traced)
            except (GutreeError, OSError, ValueError) as exc:  # printed after the record
                failure = exc
        else:
            records = [_run(spec)]
        for i, record in enumerate(records):
            if as_json:
                typer.echo(json.dumps(record))
                continue
            if i:
                typer.echo("")
            width = max(len(k) for k in record)
            for key, value in record.items():
                typer.echo(f"{key:<{width}}  {value}")
        if failure is not None:
            raise failure
        if not as_json:
            for line in lines:
                typer.echo(line)

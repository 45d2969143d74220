"""``gutree sweep``: any grid of cells, with records, tables with intervals, and resume."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from gutree.cli import run_options as opt
from gutree.cli.config_file import SWEEP, backend_from, load_config, pick
from gutree.cli.paths import check_out_dir
from gutree.cli.run_output import print_result
from gutree.domain.explore.gut.models import check_decision_model
from gutree.errors import ConfigError
from gutree.experiments.grids import sweep_cells
from gutree.experiments.names import check_names
from gutree.experiments.reproduce import DEFAULT_SEED, DEFAULT_TRIALS, default_out_dir
from gutree.experiments.spec import Cell
from gutree.experiments.sweep import sweep
from gutree.limits import ALIENS, EXPLORERS


def _items(flag: str, text: str, what: str) -> list[str]:
    """The comma-separated items of ``text``; an empty item is an error naming the flag."""
    items = [x.strip() for x in text.split(",")]
    if "" in items:
        raise ConfigError(f"{flag}: empty item in {text!r}; must be comma-separated {what}")
    return items


def parse_ints(name: str, text: str, low: int, high: int | None = None) -> list[int]:
    """``"15,20,25"`` -> ``[15, 20, 25]``; one-line error naming the option otherwise."""
    what = f"integers in [{low}, {high}]" if high is not None else f"integers >= {low}"
    try:
        values = [int(x) for x in _items(f"--{name}", text, what)]
    except ValueError as exc:
        if isinstance(exc, ConfigError):
            raise
        raise ConfigError(f"--{name}: must be comma-separated {what}, got {text!r}") from None
    if any(v < low or (high is not None and v > high) for v in values):
        raise ConfigError(f"--{name}: must be comma-separated {what}, got {text!r}")
    return values


def parse_names(text: str, flag: str = "names") -> list[str]:
    """``"gut-fc,gut-nc"`` -> ``["gut-fc", "gut-nc"]``; an empty item is an error."""
    return _items(flag, text, "names")


def _ints(
    cfg: dict[str, Any], cli: str | None, name: str, low: int, default: list[int] | None,
    high: int | None = None,
) -> list[int]:  # fmt: skip
    """A list flag of integers: the flag, else the config file's key, else ``default``."""
    if cli is not None:
        return parse_ints(name.replace("_", "-"), cli, low, high)
    if name in cfg:
        return list(cfg[name])
    if default is None:
        raise ConfigError(f"--{name}: required (comma-separated integers >= {low})")
    return default


def _names(cfg: dict[str, Any], cli: str | None, name: str, default: list[str] | None) -> list[str]:
    """A list flag of names, checked against the registries; an unknown name is an error
    naming the flag (or the config file's key) it came from."""
    flag = "--" + name.replace("_", "-")
    if cli is not None:
        values, label = parse_names(cli, flag), flag
    elif name in cfg:
        values, label = list(cfg[name]), f"config key {name}"
    elif default is None:
        raise ConfigError(f"{flag}: required (comma-separated names)")
    else:
        values, label = default, flag
    check_names({"policies": "policy"}.get(name, name), values, label)
    return values


def grid_cells(
    cfg: dict[str, Any], explorers: str | None, aliens: str | None, policies: str | None,
    alien_policy: str | None, info: str | None, mountains: str | None,
    decision_model: str | None = None,
) -> list[Cell]:  # fmt: skip
    """The sweep's cells from the flags (which win) and the config file."""
    pols = _names(cfg, policies, "policies", None)
    aps = _names(cfg, alien_policy, "alien_policy", ["self"])
    infos = _names(cfg, info, "info", ["complete"])
    return sweep_cells(
        _ints(cfg, explorers, "explorers", EXPLORERS.low, None, EXPLORERS.high),
        _ints(cfg, aliens, "aliens", ALIENS.low, None, ALIENS.high),
        pols,
        aps,
        infos,
        _ints(cfg, mountains, "mountains", 0, [0]),
        overrides=cfg.get("explore"),
        decision_model=check_decision_model(
            decision_model or cfg.get("decision_model", "paper"), "--decision-model"
        ),
    )


def _list(flag: str, help_text: str) -> Any:
    """A comma-separated flag whose default comes from the config file, then the rules."""
    return typer.Option(None, flag, help=help_text)


def register(app: typer.Typer) -> None:
    """Add the ``sweep`` command to ``app``."""

    @app.command("sweep")
    def sweep_command(
        explorers: str | None = _list("--explorers", "Explorer team sizes, e.g. 15,20,25."),
        aliens: str | None = _list("--aliens", "Alien team sizes, e.g. 30 or 20,30."),
        policies: str | None = _list(
            "--policies", "Explorer policies, e.g. gut-fc,gut-nc (see gutree policies)."
        ),
        alien_policy: str | None = _list(
            "--alien-policy", "Alien policies, e.g. self,qmix-greedy (default self)."
        ),
        info: str | None = _list(
            "--info", "Information models, e.g. complete,linear (default complete)."
        ),
        mountains: str | None = _list("--mountains", "Mountain counts, e.g. 0,2 (default 0)."),
        decision_model: str | None = _list(
            "--decision-model",
            "How GUT policies read their tree: paper, authors-code (default paper).",
        ),
        trials: int | None = opt.trials_option(),
        out: Path | None = opt.out_option(),
        seed: int | None = opt.seed_option(),
        workers: int | None = opt.workers_option(),
        backend: str | None = opt.backend_option(),
        address: str | None = opt.address_option(),
        config: Path | None = opt.config_option(),
        quiet: bool | None = opt.quiet_option(),
        force: bool = opt.force_option(),
        as_json: bool = opt.json_option(),
    ) -> None:
        """Run the cross product of the given values (not only the paper's cells)."""
        cfg = load_config(config, SWEEP)
        cells = grid_cells(
            cfg, explorers, aliens, policies, alien_policy, info, mountains, decision_model
        )
        out_dir = check_out_dir("--out", Path(pick(out, cfg, "out", None) or default_out_dir()))
        runner = backend_from(cfg, backend, workers, address)
        result = sweep(
            cells,
            out_dir,
            trials=pick(trials, cfg, "trials", DEFAULT_TRIALS),
            seed=pick(seed, cfg, "seed", DEFAULT_SEED),
            backend=runner,
            progress=not pick(quiet, cfg, "quiet", False),
            force=force,
        )
        print_result(result, as_json)

"""``gutree reproduce``: regenerate the paper's tables, figures and claims in one command."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import typer

from gutree.cli import run_options as opt
from gutree.cli.config_file import REPRODUCE, backend_from, load_config, pick
from gutree.cli.paths import check_out_dir
from gutree.cli.run_output import print_result
from gutree.errors import ConfigError
from gutree.experiments.reproduce import (
    DEFAULT_SEED,
    DEFAULT_TRIALS,
    QUICK_TRIALS,
    default_out_dir,
    reproduce,
)


def trials_per_cell(trials: int | None, quick: bool | None, cfg: Mapping[str, Any]) -> int:
    """``--trials``, else ``--quick``, else the config file's ``trials`` or ``quick``.

    ``--quick`` with ``--trials`` (or both keys in one config file) is refused: they say
    different things, and neither silently wins.
    """
    if quick and trials is not None:
        raise ConfigError(
            f"--quick and --trials: give one of them (--quick means {QUICK_TRIALS} trials per cell)"
        )
    if trials is not None:
        return trials
    if quick is None and cfg.get("quick") and "trials" in cfg:
        raise ConfigError(
            f"config keys quick and trials: give one of them (quick means {QUICK_TRIALS} trials "
            "per cell)"
        )
    if bool(pick(quick, cfg, "quick", False)):
        return QUICK_TRIALS
    return int(cfg.get("trials", DEFAULT_TRIALS))


def register(app: typer.Typer) -> None:
    """Add the ``reproduce`` command to ``app``."""

    @app.command("reproduce")
    def reproduce_command(
        trials: int | None = opt.trials_option(),
        quick: bool | None = typer.Option(
            None, "--quick/--no-quick", help=f"Smoke run: {QUICK_TRIALS} trials per cell."
        ),
        seed: int | None = opt.seed_option(),
        out: Path | None = opt.out_option(),
        workers: int | None = opt.workers_option(),
        backend: str | None = opt.backend_option(),
        address: str | None = opt.address_option(),
        config: Path | None = opt.config_option(),
        quiet: bool | None = opt.quiet_option(),
        force: bool = opt.force_option(),
        as_json: bool = opt.json_option(),
    ) -> None:
        """Run every cell of the paper's experiments and write records, tables, figures,
        report.md and report.html; rerunning on the same --out resumes."""
        cfg = load_config(config, REPRODUCE)
        n = trials_per_cell(trials, quick, cfg)
        out_dir = check_out_dir("--out", Path(pick(out, cfg, "out", None) or default_out_dir()))
        runner = backend_from(cfg, backend, workers, address)
        result = reproduce(
            out_dir,
            trials=n,
            seed=pick(seed, cfg, "seed", DEFAULT_SEED),
            backend=runner,
            progress=not pick(quiet, cfg, "quiet", False),
            overrides=cfg.get("explore"),
            include_learned=bool(cfg.get("include_learned", True)),
            force=force,
        )
        print_result(result, as_json)

"""``gutree reproduce``: regenerate the paper's tables, figures and claims in one command."""

from __future__ import annotations

from pathlib import Path

import typer

from gutree.cli.config_file import REPRODUCE, backend_from, load_config, pick
from gutree.cli.run_output import print_result
from gutree.experiments.reproduce import (
    DEFAULT_SEED,
    DEFAULT_TRIALS,
    QUICK_TRIALS,
    default_out_dir,
    reproduce,
)


def register(app: typer.Typer) -> None:
    """Add the ``reproduce`` command to ``app``."""

    @app.command("reproduce")
    def reproduce_command(
        trials: int | None = typer.Option(
            None, "--trials", help=f"Trials per cell (default {DEFAULT_TRIALS}).", min=1
        ),
        quick: bool | None = typer.Option(
            None, "--quick/--no-quick", help=f"Smoke run: {QUICK_TRIALS} trials per cell."
        ),
        seed: int | None = typer.Option(
            None, "--seed", help=f"Root seed of every trial (default {DEFAULT_SEED})."
        ),
        out: Path | None = typer.Option(
            None, "--out", help="Output directory (default results/<timestamp>/)."
        ),
        workers: int | None = typer.Option(
            None, "--workers", help="Worker processes (default: all cores).", min=1
        ),
        backend: str | None = typer.Option(None, "--backend", help="local or ray."),
        address: str | None = typer.Option(None, "--address", help="Ray cluster address."),
        config: Path | None = typer.Option(None, "--config", help="YAML or TOML config file."),
        quiet: bool | None = typer.Option(None, "--quiet/--no-quiet", help="No progress bar."),
        as_json: bool = typer.Option(False, "--json", help="Print a JSON summary on stdout."),
    ) -> None:
        """Run every cell of the paper's experiments and write records, tables, figures,
        report.md and report.html; rerunning on the same --out resumes."""
        cfg = load_config(config, REPRODUCE)
        is_quick = bool(pick(quick, cfg, "quick", False))
        n = pick(trials, cfg, "trials", QUICK_TRIALS if is_quick else DEFAULT_TRIALS)
        out_dir = Path(pick(out, cfg, "out", None) or default_out_dir())
        runner = backend_from(cfg, backend, workers, address)
        result = reproduce(
            out_dir,
            trials=n,
            seed=pick(seed, cfg, "seed", DEFAULT_SEED),
            backend=runner,
            progress=not pick(quiet, cfg, "quiet", False),
            overrides=cfg.get("explore"),
            include_learned=bool(cfg.get("include_learned", True)),
        )
        print_result(result, as_json)

"""The flags ``gutree sweep`` and ``gutree reproduce`` share, each with its default in its
help text (a flag left out takes the ``--config`` file's key, then this default)."""

from __future__ import annotations

from typing import Any

import typer

from gutree.experiments.reproduce import DEFAULT_SEED, DEFAULT_TRIALS


def trials_option(what: str = "Trials per cell") -> Any:
    """``--trials``."""
    return typer.Option(None, "--trials", min=1, help=f"{what} (default {DEFAULT_TRIALS}).")


def seed_option() -> Any:
    """``--seed``."""
    return typer.Option(None, "--seed", help=f"Root seed of every trial (default {DEFAULT_SEED}).")


def out_option() -> Any:
    """``--out``."""
    return typer.Option(None, "--out", help="Output directory (default results/<timestamp>/).")


def workers_option() -> Any:
    """``--workers``."""
    return typer.Option(None, "--workers", min=1, help="Worker processes (default: all cores).")


def backend_option() -> Any:
    """``--backend``."""
    return typer.Option(None, "--backend", help="local or ray (default local).")


def address_option() -> Any:
    """``--address``."""
    return typer.Option(None, "--address", help="Ray cluster address (--backend ray only).")


def config_option() -> Any:
    """``--config``."""
    return typer.Option(None, "--config", help="YAML or TOML config file (default: none).")


def quiet_option() -> Any:
    """``--quiet/--no-quiet``."""
    return typer.Option(None, "--quiet/--no-quiet", help="No progress bar (default --no-quiet).")


def force_option() -> Any:
    """``--force``."""
    return typer.Option(
        False, "--force", help="Replace another run held by --out (deletes its records)."
    )


def json_option() -> Any:
    """``--json``."""
    return typer.Option(False, "--json", help="Print a JSON summary on stdout.")

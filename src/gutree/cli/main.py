"""Entry point of the ``gutree`` command.

Each command lives in its own module under ``gutree.cli`` and exposes
``register(app: typer.Typer) -> None``. User errors (``ValueError`` and gutree's own
errors) are printed as one line on stderr with a non-zero exit status, never as a
traceback.
"""

from __future__ import annotations

import sys

import typer
from typer.exceptions import TyperException

from gutree import __version__
from gutree.cli import (
    calibrate,
    decide,
    landscape,
    policies,
    replay,
    report,
    reproduce,
    simulate,
    solve,
    sweep,
)
from gutree.errors import GutreeError
from gutree.experiments.runner import RunInterrupted

#: Exit status of an interrupted command (128 + SIGINT).
INTERRUPTED = 130

app = typer.Typer(
    name="gutree",
    help="Game-theoretic Utility Tree: solve games, decide, simulate and reproduce the paper.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    # plain click help: flags without a type column (rich's shows <bool> for --help too)
    rich_markup_mode=None,
    # every option shows its default (an option whose default comes from --config or a
    # rule says so in its show_default text)
    context_settings={"show_default": True},
)

for _module in (
    solve, decide, landscape, simulate, sweep, reproduce, calibrate, report, replay, policies
):  # fmt: skip
    _module.register(app)


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"gutree {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: bool = typer.Option(
        False,
        "--version",
        help="Print gutree's version and exit.",
        is_eager=True,
        callback=_print_version,
    ),
) -> None:
    """Game-theoretic Utility Tree: solve games, decide, simulate and reproduce the paper."""


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; return the process exit status.

    Usage errors (typer's own ``TyperException`` family: a bad option value, a missing
    argument) and user errors (``ValueError``, gutree's errors, a missing file) are printed
    as one ``error: ...`` line on stderr; nothing the user typed produces a traceback.
    """
    try:
        code = app(args=argv, standalone_mode=False)
    except TyperException as exc:
        typer.echo(f"error: {exc.format_message()}", err=True)
        return int(exc.exit_code) or 2
    except RunInterrupted as exc:  # Ctrl-C during a run: how many trials are saved
        typer.echo(str(exc), err=True)
        return INTERRUPTED
    except (ValueError, GutreeError, OSError) as exc:
        typer.echo(f"error: {exc}", err=True)
        return 2
    except typer.Exit as exc:
        return int(exc.exit_code or 0)
    except (typer.Abort, KeyboardInterrupt):
        typer.echo("aborted", err=True)
        return INTERRUPTED
    if code == INTERRUPTED:  # typer returns Ctrl-C outside a run as exit status 130
        typer.echo("aborted", err=True)
    return int(code) if isinstance(code, int) else 0


if __name__ == "__main__":
    sys.exit(main())

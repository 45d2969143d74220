"""Run the experiments' CLI commands the way ``gutree.cli.main.main`` does (tests only).

``run_cli`` uses ``standalone_mode=False``; ValueError/GutreeError/OSError and click errors
become one ``error: ...`` line with exit status 2, as in ``gutree.cli.main``. typer 0.29
vendors click (``typer._click``), whose exceptions are not ``click.ClickException``:
both are caught here, and the value ``app(...)`` returns is the exit status. The app holds
the ``reproduce``, ``sweep`` and ``simulate`` commands (the integrator wires them into
``main``). ``fake_trials`` selects the fake trial fixture through ``GUTREE_TRIAL_FN``.
"""

from __future__ import annotations

from pathlib import Path

import click
import pytest
import typer
from typer._click.exceptions import ClickException as TyperClickException

from gutree.cli import reproduce, simulate, sweep
from gutree.errors import GutreeError

FAKE_DIR = Path(__file__).resolve().parent
FAKE = "experiments_fake_trial:fake_trial_record"


def run_cli(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """Run like ``gutree.cli.main.main``; return (exit status, stdout, stderr)."""
    app = typer.Typer(add_completion=False, pretty_exceptions_enable=False)
    for module in (reproduce, sweep, simulate):
        module.register(app)
    code = 0
    try:
        result = app(args=args, standalone_mode=False)
        code = int(result or 0)
    except (ValueError, GutreeError, OSError) as exc:
        typer.echo(f"error: {exc}", err=True)
        code = 2
    except (click.ClickException, TyperClickException) as exc:
        typer.echo(f"error: {exc.format_message()}", err=True)
        code = exc.exit_code
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.fixture
def fake_trials(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.syspath_prepend(str(FAKE_DIR))
    monkeypatch.setenv("GUTREE_TRIAL_FN", FAKE)


def assert_one_line_error(code: int, err: str, *needles: str) -> None:
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])

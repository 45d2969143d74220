"""``gutree simulate --help`` lists the valid names and shows every default."""

from __future__ import annotations

import re

from typer.testing import CliRunner

from gutree.cli.main import app
from gutree.cli.simulate import DEFAULTS
from gutree.experiments.names import allowed


def _help() -> str:
    result = CliRunner().invoke(app, ["simulate", "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.output
    return re.sub(r"\s+", " ", result.output)


def test_help_lists_the_registered_names() -> None:
    text = _help()
    for kind in ("policy", "alien_policy", "info"):
        assert ", ".join(allowed(kind)) in text, kind


def test_help_shows_every_default_and_says_no_flag_is_required() -> None:
    text = _help()
    for flag, value in DEFAULTS.items():
        row = text.split(f"--{flag.replace('_', '-')} ", 1)[1].split(" --", 1)[0]
        assert f"[default: ({value})]" in row, flag
    assert "No flag is required" in text
    assert "required" not in text.replace("No flag is required", "")

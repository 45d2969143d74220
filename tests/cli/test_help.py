"""``--help`` of every command: defaults shown, no type column for flags."""

from __future__ import annotations

import re

import pytest
from typer.testing import CliRunner

from gutree.cli.main import app
from gutree.experiments.reproduce import DEFAULT_SEED, DEFAULT_TRIALS

COMMANDS = sorted(c.name for c in app.registered_commands if c.name)


def _help(*args: str) -> str:
    result = CliRunner().invoke(app, [*args, "--help"], terminal_width=100)
    assert result.exit_code == 0, result.output
    return re.sub(r"\s+", " ", result.output)  # wrapped lines joined


@pytest.mark.parametrize(
    "command", [[], *([c] for c in COMMANDS)], ids=lambda c: c[0] if c else "gutree"
)
def test_flags_have_no_type_and_help_is_plain(command: list[str]) -> None:
    text = _help(*command)
    assert "<bool>" not in text
    assert "--help Show this message and exit." in text


@pytest.mark.parametrize("command", ["sweep", "reproduce"])
def test_run_commands_show_every_default(command: str) -> None:
    text = _help(command)
    for needle in (f"(default {DEFAULT_TRIALS})", f"(default {DEFAULT_SEED})",
                   "(default results/<timestamp>/)", "(default: all cores)",
                   "(default local)", "(default --no-quiet)"):  # fmt: skip
        assert needle in text, needle
    if command == "sweep":
        for needle in ("(default self)", "(default complete)", "(default 0)", "(default paper)"):
            assert needle in text, needle


def test_a_typed_default_is_shown_by_click() -> None:
    assert "--rule <str> map, greedy or sample. [default: map]" in _help("decide")

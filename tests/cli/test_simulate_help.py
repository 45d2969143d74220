"""``gutree simulate --help`` lists the valid names and shows every default."""

from __future__ import annotations

import re

from typer.testing import CliRunner

from gutree.cli.main import app
from gutree.cli.simulate import DEFAULTS
from gutree.experiments.names import allowed

PAPER = {
    "policy": ("gut-nc", "qmix-greedy", "gut-pc", "gut-fc"),
    "alien_policy": ("self", "qmix-greedy"),
    "info": ("complete", "linear", "poly", "learned"),
}


def _help() -> str:
    result = CliRunner().invoke(app, ["simulate", "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.output
    return re.sub(r"\s+", " ", result.output)


LABELS = {
    "policy": "Explorer policy:",
    "alien_policy": "Alien policy:",
    "info": "Information model:",
}


def test_help_lists_the_registered_names() -> None:
    # the names registered when the CLI was built (a test's conftest may register more
    # later in the same process): every one listed is registered, the paper's always are
    text = _help()
    for kind, label in LABELS.items():
        listed = text.split(label, 1)[1].split(".", 1)[0].split(",")
        names = [n.strip() for n in listed]
        assert set(names) <= set(allowed(kind)), kind
        assert names[: len(PAPER[kind])] == list(PAPER[kind]), kind


def test_help_shows_every_default_and_says_no_flag_is_required() -> None:
    text = _help()
    for flag, value in DEFAULTS.items():
        row = text.split(f"--{flag.replace('_', '-')} ", 1)[1].split(" --", 1)[0]
        assert f"[default: ({value})]" in row, flag
    assert "No flag is required" in text
    assert "required" not in text.replace("No flag is required", "")

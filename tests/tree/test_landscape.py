"""gutree.tree.landscape on a small hand-made tree, and the Explore grid's properties."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np
import pytest

from gutree.tree import GUT, Level
from gutree.tree.landscape import landscape_rows, plot_landscape, sensitivity, to_csv, to_markdown


def _utility(states: object, batch_size: int, paths: np.ndarray) -> np.ndarray:
    # state a: matching pennies scaled by a (mixed); state b > 0 flips to a dominant row
    s = np.asarray(states, dtype=float)
    a, b = s[:, 0], s[:, 1]
    base = np.array([[1.0, -1.0], [-1.0, 1.0]])
    mats = a[:, None, None] * base + b[:, None, None] * np.array([[0.0, 0.0], [5.0, 5.0]])
    return np.broadcast_to(mats[:, None], (batch_size, paths.shape[0], 2, 2)).copy()


GUT1 = GUT([Level("only", ("Up", "Down"), ("Left", "Right"), _utility)])
STATES = np.array([[1.0, 0.0], [2.0, 0.0], [1.0, 1.0], [2.0, 1.0]])
SETTINGS = [{"a": a, "b": b} for a, b in STATES]


def test_rows_hold_choices_purity_and_strategies() -> None:
    rows = landscape_rows(GUT1, STATES, SETTINGS)
    assert len(rows) == 8 and {r["rule"] for r in rows} == {"map", "greedy"}
    first = rows[0]
    assert first["only_pure"] is False and first["only_x"] == "0.5;0.5"
    assert rows[2]["only_row"] == "Down" and rows[2]["only_pure"] is True
    assert 0 < first["joint_probability"] <= 1


def test_sensitivity_finds_the_factor_that_matters() -> None:
    rows = landscape_rows(GUT1, STATES, SETTINGS, rules=("map",))
    (s,) = sensitivity(rows, ("a", "b"), ("only_row",), by=("rule",))
    assert s["b"] is True and s["a"] is False and s["distinct"] == 2 and s["mixed"] == 0.5


def test_csv_and_markdown(tmp_path: Path) -> None:
    rows = landscape_rows(GUT1, STATES, SETTINGS)
    text = to_csv(rows, tmp_path / "t.csv")
    assert next(iter(csv.DictReader(io.StringIO(text))))["only_row"] == rows[0]["only_row"]
    md = to_markdown(rows, ["a", "b", "only_row", "only_pure"])
    assert md.splitlines()[0] == "| a | b | only_row | only_pure |" and "| no |" in md


def test_plot_writes_a_png(tmp_path: Path) -> None:
    rows = landscape_rows(GUT1, STATES, SETTINGS)
    path = tmp_path / "f.png"
    plot_landscape(rows, x="a", y=("b",), levels=("only",), panels=("rule",), path=path)
    assert path.read_bytes()[:4] == b"\x89PNG"


def test_bad_input() -> None:
    with pytest.raises(ValueError, match="at least one grid point"):
        landscape_rows(GUT1, STATES[:0], [])
    with pytest.raises(ValueError, match="rules must be 'map' or 'greedy'"):
        landscape_rows(GUT1, STATES, SETTINGS, rules=("sample",))

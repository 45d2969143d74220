"""``gutree landscape``: writes the table and figures; --json; errors."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from gutree.cli import landscape


def _app() -> typer.Typer:
    app = typer.Typer(add_completion=False)
    landscape.register(app)

    @app.command("noop")
    def _noop() -> None:
        """Nothing."""

    return app


@pytest.mark.slow
def test_writes_table_figures_and_json(tmp_path: Path) -> None:
    out = tmp_path / "land"
    result = CliRunner().invoke(_app(), ["landscape", "--out", str(out), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    for name in (
        "landscape.csv",
        "sensitivity.csv",
        "landscape.md",
        "landscape_map.png",
        "landscape_greedy.png",
    ):
        assert (out / name).stat().st_size > 0
    assert (out / "landscape_map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with (out / "landscape.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == data["rows"] == 288 * 8
    # the level-1 property: energy model, m/n > 4/9 -> Defend in every row
    for r in rows:
        if r["ability_model"] == "energy" and float(r["m_over_n"]) > 4 / 9:
            assert r["what_row"] == "Defend"
    sens = {
        (s["utility_sign"], s["ability_model"], s["rule"], s["output"]): s
        for s in data["sensitivity"]
    }
    key = ("minus", "energy", "map", "what_row")
    assert sens[key]["m_over_n"] and not sens[key]["explorer_energy"]
    assert sens[("minus", "energy-hp", "map", "what_row")]["explorer_hp"]


def test_out_must_be_a_directory(tmp_path: Path) -> None:
    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(ValueError, match="exists and is not a directory"):
        _app()(args=["landscape", "--out", str(f)], standalone_mode=False)

"""``gutree solve``: output, JSON, CSV files, labels, and one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from gutree.cli import solve as solve_cli


def _app() -> typer.Typer:
    app = typer.Typer(pretty_exceptions_enable=False)

    @app.callback()
    def _root() -> None:
        """Group mode, as in gutree.cli.main."""

    solve_cli.register(app)
    return app


def _run(args: list[str]) -> tuple[int, str]:
    result = CliRunner().invoke(_app(), ["solve", *args])
    return result.exit_code, result.output


def test_text_output_with_labels() -> None:
    code, out = _run(["[[3,-1],[-2,4]]", "--row-labels", "A,B", "--col-labels", "X,Y"])
    assert code == 0
    assert "A: 0.6" in out and "B: 0.4" in out
    assert "X: 0.5" in out and "Y: 0.5" in out
    assert "value: 1" in out
    assert "method 2x2" in out


def test_json_output() -> None:
    code, out = _run(["[[3,-1],[-2,4]]", "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["row_strategy"] == pytest.approx([0.6, 0.4])
    assert data["col_strategy"] == pytest.approx([0.5, 0.5])
    assert data["value"] == pytest.approx(1.0)
    assert data["is_pure"] is False


def test_csv_file_and_method(tmp_path: Path) -> None:
    f = tmp_path / "payoffs.csv"
    f.write_text("1,5,2\n4,6,5\n3,0,7\n")
    code, out = _run(["--file", str(f), "--method", "lp", "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["row_strategy"] == [0.0, 1.0, 0.0]
    assert data["value"] == 4.0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["[[3,-1],[-2]]"], "payoffs: rows have different lengths [2, 1]"),
        (["[[3,-1"], "payoffs: not a JSON matrix like [[3,-1],[-2,4]]"),
        (['[[1,"x"]]'], "payoffs: entries must be numbers, got 'x'"),
        (["[[3,-1],[-2,4]]", "--row-labels", "A"], "row_labels: expected 2 labels"),
        (["[[1,-1],[-1,1]]", "--method", "pure"], "method 'pure': the game has no saddle point"),
        (["[[1]]", "--method", "simplex"], "--method: must be one of auto, pure, 2x2"),
        ([], "payoffs: give exactly one of MATRIX or --file"),
        (["--file", "/nonexistent/x.csv"], "--file: no such file '/nonexistent/x.csv'"),
        (["[]"], "payoffs: must be 2-D"),
    ],
)
def test_bad_input_raises_one_line_value_error(args: list[str], message: str) -> None:
    result = CliRunner().invoke(_app(), ["solve", *args])
    assert result.exit_code != 0
    assert isinstance(result.exception, ValueError)
    text = str(result.exception)
    assert "\n" not in text
    assert message in text


def test_bad_csv(tmp_path: Path) -> None:
    f = tmp_path / "bad.csv"
    f.write_text("1,2\n3,x\n")
    with pytest.raises(ValueError, match=r"--file: line 2 is not comma-separated numbers"):
        solve_cli.run_solve(None, f, None, None, "auto", False)


def test_through_gutree_main(capsys: pytest.CaptureFixture[str]) -> None:
    from gutree.cli.main import main

    assert main(["solve", "[[3,-1],[-2,4]]", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["value"] == pytest.approx(1.0)
    assert main(["solve", "[[3,-1],[-2]]"]) == 2
    err = capsys.readouterr().err
    assert err == "error: payoffs: rows have different lengths [2, 1]\n"


def test_config_file_gives_payoffs_labels_and_method(tmp_path: Path) -> None:
    cfg = tmp_path / "game.yaml"
    cfg.write_text(
        "payoffs: [[3, -1], [-2, 4]]\nrow_labels: [A, B]\ncol_labels: [X, Y]\nmethod: lp\n"
    )
    code, out = _run(["--config", str(cfg), "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["row_strategy"] == pytest.approx([0.6, 0.4])
    assert data["row_labels"] == ["A", "B"] and data["col_labels"] == ["X", "Y"]
    # the command line wins over the file
    code, out = _run(["[[1,0],[0,1]]", "--config", str(cfg), "--row-labels", "P,Q"])
    assert code == 0 and "P: 0.5" in out and "X: 0.5" in out


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("payoff: [[1]]\n", "config key payoff: unknown; allowed keys: col_labels"),
        ("payoffs: [[1, 2], [3]]\n", "config key payoffs: must be a non-empty list of equal"),
        ("method: simplex\n", "config key method: must be one of auto, pure"),
    ],
)
def test_config_file_errors_name_the_key(tmp_path: Path, text: str, message: str) -> None:
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(text)
    with pytest.raises(ValueError, match=message):
        solve_cli.run_solve(None, None, None, None, None, False, cfg)


@pytest.mark.parametrize(
    ("matrix", "lengths"), [("[[1,2],[3]]", "[2, 1]"), ("[[1],[2,3],[4]]", "[1, 2, 1]")]
)
def test_ragged_rows_are_reported_row_by_row(
    matrix: str, lengths: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from gutree.cli.main import main

    assert main(["solve", matrix]) == 2
    assert capsys.readouterr().err == f"error: payoffs: rows have different lengths {lengths}\n"
    f = tmp_path / "ragged.csv"
    f.write_text("\n".join(",".join(map(str, r)) for r in json.loads(matrix)) + "\n")
    assert main(["solve", "--file", str(f)]) == 2
    assert capsys.readouterr().err == f"error: --file: rows have different lengths {lengths}\n"

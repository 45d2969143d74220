"""``gutree solve``: solve one zero-sum game given inline or in a CSV file."""

from __future__ import annotations

import json
from pathlib import Path
from typing import cast

import numpy as np
import typer

from gutree.cli.config_file import SOLVE, load_config, pick
from gutree.games import ZeroSumGame, solve
from gutree.games.equilibrium import Equilibrium
from gutree.games.solver import Method

_METHODS = ("auto", "pure", "2x2", "support", "lp", "gambit")


def parse_matrix(text: str) -> list[list[float]]:
    """Parse ``'[[3,-1],[-2,4]]'`` (JSON) into rows of numbers; ValueError naming the problem."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f"payoffs: not a JSON matrix like [[3,-1],[-2,4]] ({exc.msg})") from None
    if not isinstance(data, list) or not all(isinstance(row, list) for row in data):
        raise ValueError("payoffs: must be a list of rows, like [[3,-1],[-2,4]]")
    lengths = [len(row) for row in data]
    if len(set(lengths)) > 1:
        raise ValueError(f"payoffs: rows have different lengths {lengths}")
    for row in data:
        for v in row:
            if isinstance(v, bool) or not isinstance(v, int | float):
                raise ValueError(f"payoffs: entries must be numbers, got {v!r}")
    return [[float(v) for v in row] for row in data]


def read_csv(path: Path) -> list[list[float]]:
    """Read a payoff matrix from a CSV file (comma-separated numbers, one row per line)."""
    if not path.is_file():
        raise ValueError(f"--file: no such file {str(path)!r}")
    rows: list[list[float]] = []
    for n, line in enumerate(path.read_text().splitlines(), start=1):
        if not line.strip():
            continue
        try:
            rows.append([float(cell) for cell in line.split(",")])
        except ValueError:
            raise ValueError(f"--file: line {n} is not comma-separated numbers: {line!r}") from None
    if not rows:
        raise ValueError(f"--file: {str(path)!r} holds no numbers")
    lengths = [len(r) for r in rows]
    if len(set(lengths)) > 1:
        raise ValueError(f"--file: rows have different lengths {lengths}")
    return rows


def _labels(text: str | None) -> list[str] | None:
    return None if text is None else [s.strip() for s in text.split(",")]


def format_text(game: ZeroSumGame, eq: Equilibrium) -> str:
    """Human-readable report of an equilibrium."""
    r, c = game.shape
    rl = game.row_labels or tuple(f"r{i}" for i in range(r))
    cl = game.col_labels or tuple(f"c{j}" for j in range(c))
    lines = [f"row strategy ({'pure' if eq.is_pure else 'mixed'}, method {eq.method}):"]
    lines += [f"  {name}: {p:.10g}" for name, p in zip(rl, eq.row_strategy, strict=True)]
    lines.append("col strategy:")
    lines += [f"  {name}: {p:.10g}" for name, p in zip(cl, eq.col_strategy, strict=True)]
    lines.append(f"value: {eq.value:.10g}")
    return "\n".join(lines)


def to_json(game: ZeroSumGame, eq: Equilibrium) -> str:
    """JSON report of an equilibrium."""
    out: dict[str, object] = {
        "row_strategy": [float(p) for p in eq.row_strategy],
        "col_strategy": [float(p) for p in eq.col_strategy],
        "value": float(eq.value),
        "is_pure": bool(eq.is_pure),
        "method": eq.method,
    }
    if game.row_labels is not None:
        out["row_labels"] = list(game.row_labels)
    if game.col_labels is not None:
        out["col_labels"] = list(game.col_labels)
    return json.dumps(out)


def run_solve(
    matrix: str | None,
    file: Path | None,
    row_labels: str | None,
    col_labels: str | None,
    method: str | None,
    as_json: bool,
    config: Path | None = None,
) -> str:
    """Parse, solve and format; the testable body of the command.

    ``config`` (YAML or TOML) may give ``payoffs`` (a list of rows), ``file``,
    ``row_labels``, ``col_labels`` (lists), ``method`` and ``json``; the command line wins.
    """
    cfg = load_config(config, SOLVE)
    if matrix is None and file is None:
        rows_cfg, file_cfg = cfg.get("payoffs"), cfg.get("file")
        if rows_cfg is not None and file_cfg is not None:
            raise ValueError("config: give one of the keys payoffs and file, not both")
        file = Path(file_cfg) if file_cfg is not None else None
    else:
        rows_cfg = None
    if rows_cfg is None and (matrix is None) == (file is None):
        raise ValueError("payoffs: give exactly one of MATRIX or --file")
    method = pick(method, cfg, "method", "auto")
    if method not in _METHODS:
        raise ValueError(f"--method: must be one of {', '.join(_METHODS)}, got {method!r}")
    as_json = as_json or bool(cfg.get("json", False))
    if rows_cfg is not None:
        rows = [[float(v) for v in row] for row in rows_cfg]
    elif matrix is not None:
        rows = parse_matrix(matrix)
    else:
        rows = read_csv(file)  # type: ignore[arg-type]
    rl = _labels(row_labels) if row_labels is not None else cfg.get("row_labels")
    cl = _labels(col_labels) if col_labels is not None else cfg.get("col_labels")
    game = ZeroSumGame(np.array(rows, dtype=np.float64), rl, cl)
    eq = solve(game, method=cast(Method, method))  # checked against _METHODS above
    return to_json(game, eq) if as_json else format_text(game, eq)


def register(app: typer.Typer) -> None:
    """Add the ``solve`` command to ``app``."""

    @app.command("solve")
    def solve_command(
        matrix: str | None = typer.Argument(
            None, help="Row player's payoffs as JSON, e.g. '[[3,-1],[-2,4]]'."
        ),
        file: Path | None = typer.Option(None, "--file", help="CSV file of the payoff matrix."),
        row_labels: str | None = typer.Option(None, "--row-labels", help="e.g. A,B"),
        col_labels: str | None = typer.Option(None, "--col-labels", help="e.g. X,Y"),
        method: str | None = typer.Option(
            None, "--method", help="auto|pure|2x2|support|lp|gambit (default auto)"
        ),
        as_json: bool = typer.Option(False, "--json", help="Print JSON."),
        config: Path | None = typer.Option(
            None, "--config", help="YAML/TOML file: payoffs, file, labels, method, json."
        ),
    ) -> None:
        """Solve a zero-sum game: both optimal strategies and the value."""
        typer.echo(run_solve(matrix, file, row_labels, col_labels, method, as_json, config))

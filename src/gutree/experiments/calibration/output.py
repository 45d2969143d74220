"""The fit table as text, JSON and CSV files (``gutree calibrate --out DIR``).

Files: ``fit.csv`` (one row per policy and statistic: both sides' n, mean, sd, floored se,
and z), ``evaluations.csv`` (every evaluated candidate: number, stage, scales, objective)
and ``calibration.json`` (all of it, plus the run's trials, seed and budget).
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from gutree.experiments.calibration.evaluate import authors_orders
from gutree.experiments.calibration.fit import CalibrationResult
from gutree.experiments.calibration.objective import AGREE_Z, FitRow, FitTable, Summary
from gutree.experiments.calibration.scan import ScanResult

FIT_CSV, EVALUATIONS_CSV, JSON_FILE = "fit.csv", "evaluations.csv", "calibration.json"
#: The reference cell, as the printouts name it.
CELL_TEXT = "25v25 complete, no mountains, aliens self"


def scales_text(scales: Iterable[tuple[str, float]]) -> str:
    """``name=value`` pairs as the printouts write them."""
    return " ".join(f"{k}={v:g}" for k, v in scales)


SIDE_FIELDS = ("n", "mean", "sd", "se")


def _side(summary: Summary | None) -> dict[str, Any]:
    if summary is None:
        return dict.fromkeys(SIDE_FIELDS)
    return {"n": summary.n, "mean": summary.mean, "sd": summary.sd, "se": summary.se}


def row_dict(row: FitRow) -> dict[str, Any]:
    """One fit-table row as a flat dict (``ours_*``, ``authors_*``, ``z``)."""
    out: dict[str, Any] = {"policy": row.policy, "statistic": row.statistic}
    for side, summary in (("ours", row.ours), ("authors", row.authors)):
        out.update({f"{side}_{k}": v for k, v in _side(summary).items()})
    out["z"] = row.z
    return out


def result_dict(result: CalibrationResult) -> dict[str, Any]:
    """The whole result as plain JSON data."""
    table = result.table
    return {
        "mode": result.mode,
        "trials": result.trials,
        "seed": result.seed,
        "budget": result.budget,
        "decision_model": result.decision_model,
        "world": result.world,
        "scales": result.scales,
        "objective_name": result.objective,
        "objective": table.value(result.objective),
        "sum_z2": table.objective,
        "terms": table.terms,
        "orders": dict(result.orders),
        "readings": {p: dict(r) for p, r in result.readings.items()},
        "authors_orders": authors_orders(),
        "within_2se": table.agree,
        "rows": [row_dict(r) for r in table.rows],
        "evaluations": [
            {"index": e.index, "stage": e.stage, **e.values, "objective": e.objective}
            for e in result.evaluations
        ],
    }


def _cell(summary: Summary | None, digits: int) -> str:
    return "n/a" if summary is None else f"{summary.mean:.{digits}f} ({summary.se:.{digits}f})"


def format_result(result: CalibrationResult) -> str:
    """The fit table and the scales, as printed by ``gutree calibrate``."""
    scales = scales_text(result.scales.items())
    lines = [
        f"calibrate ({result.mode}): {result.world}, {CELL_TEXT}; "
        f"{result.trials} trials a policy, seed {result.seed}, decision model "
        f"{result.decision_model}"
        + (f", {len(result.evaluations)} of {result.budget} evaluations" if result.budget else ""),
        f"scales: {scales}",
        f"{'policy':12s} {'statistic':22s} {'ours (se)':>18s} {'authors (se)':>18s} {'z':>7s}",
    ]
    for row in result.table.rows:
        digits = 3 if row.statistic in ("win_rate", "attack_share") else 1
        z = "n/a" if row.z is None else f"{row.z:+.2f}"
        lines.append(
            f"{row.policy:12s} {row.statistic:22s} {_cell(row.ours, digits):>18s} "
            f"{_cell(row.authors, digits):>18s} {z:>7s}"
        )
    t = result.table
    if result.objective == "sum-z2":
        lines.append(
            f"objective {t.objective:.3f} over {t.terms} of {len(t.rows)} statistics; "
            f"{t.agree} of {t.terms} within {AGREE_Z:g} combined standard errors"
        )
    else:
        lines.append(
            f"objective ({result.objective}) {t.value(result.objective):.3f}, sum of z^2 "
            f"{t.objective:.3f} over {t.terms} of {len(t.rows)} statistics; {t.agree} of "
            f"{t.terms} within {AGREE_Z:g} combined standard errors"
        )
    if result.readings:
        lines.append("readings picked: " + "; ".join(
            f"{p} " + ",".join(f"{k}={v}" for k, v in r.items())
            for p, r in result.readings.items()))  # fmt: skip
    lines += direction_lines(result.table)
    if result.orders:
        theirs = authors_orders()
        lines.append("orders a trial (attack + defend; not in the count): " + ", ".join(
            f"{p} {v:.0f} (authors {theirs.get(p, float('nan')):.0f})"
            for p, v in result.orders.items()))  # fmt: skip
    return "\n".join(lines)


#: The records' direction between the policies (acceptance 2 of the fidelity issue): GUT
#: (FC) against each other policy, on explorers lost and aliens killed.
DIRECTIONS = (("gut-fc", "qmix-greedy"), ("gut-fc", "gut-nc"))
DIRECTION_STATISTICS = ("explorers_lost", "aliens_killed")
#: The normal quantile of a two-sided 95% interval.
Z95 = 1.959963984540054


def direction(table: FitTable, a: str, b: str, statistic: str) -> tuple[float, float, float] | None:
    """``mean_a - mean_b`` of ``statistic`` in our trials, with its 95% interval (normal,
    the unfloored sample SDs: ``Z95 * sqrt(sd_a**2 / n_a + sd_b**2 / n_b)``); None if a
    policy has no value."""
    rows = {(r.policy, r.statistic): r.ours for r in table.rows}
    sa, sb = rows.get((a, statistic)), rows.get((b, statistic))
    if sa is None or sb is None:
        return None
    diff = sa.mean - sb.mean
    half = Z95 * math.sqrt(sa.sd**2 / sa.n + sb.sd**2 / sb.n)
    return diff, diff - half, diff + half


def direction_lines(table: FitTable) -> list[str]:
    """Ours against the authors' direction, one line a pair of policies and statistic."""
    authors = {(r.policy, r.statistic): r.authors for r in table.rows}
    lines = []
    for a, b in DIRECTIONS:
        for stat in DIRECTION_STATISTICS:
            found = direction(table, a, b, stat)
            ta, tb = authors.get((a, stat)), authors.get((b, stat))
            if found is None or ta is None or tb is None:
                continue
            diff, low, high = found
            lines.append(f"direction: {a} - {b} {stat}: {diff:+.1f} [{low:+.1f}, {high:+.1f}] "
                         f"(authors {ta.mean - tb.mean:+.1f})")  # fmt: skip
    return lines


def write_result(result: CalibrationResult, out: Path) -> list[Path]:
    """Write ``fit.csv``, ``evaluations.csv`` and ``calibration.json`` under ``out``."""
    data = result_dict(result)
    return _write_files(out, data, ((FIT_CSV, "rows"), (EVALUATIONS_CSV, "evaluations")), JSON_FILE)


def _write_files(
    out: Path, data: dict[str, Any], tables: tuple[tuple[str, str], ...], json_name: str
) -> list[Path]:
    """Each ``(file, key)`` of ``tables`` as a CSV of ``data[key]``, then ``data`` as JSON,
    under ``out`` (created); the paths in that order."""
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / name for name, _ in tables]
    for path, (_, key) in zip(paths, tables, strict=True):
        _write_csv(path, data[key])
    paths.append(out / json_name)
    paths[-1].write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return paths


def _write_csv(path: Path, rows: list[dict[str, Any]]) -> None:
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


SCAN_CSV, SCAN_REACH_CSV, SCAN_JSON = "scan.csv", "scan_reach.csv", "scan.json"


def _row_key(row: FitRow, prefix: str = "z") -> str:
    return f"{prefix}_{row.policy}_{row.statistic}".replace("-", "_")


def scan_dict(result: ScanResult) -> dict[str, Any]:
    """A scan as plain JSON data: every point (scales, objective, agreeing, each z and
    our mean of each statistic), the reach of each statistic, and the best points."""
    return {
        "mode": "scan",
        "world": result.world,
        "decision_model": result.decision_model,
        "trials": result.trials,
        "seed": result.seed,
        "points_per_scale": result.points_per_scale,
        "axes": dict(result.axes),
        "best_objective": result.best_objective.index,
        "most_agreeing": result.most_agreeing.index,
        "points": [
            {
                "index": p.index,
                **p.values,
                "objective": p.table.value(result.objective),
                "sum_z2": p.table.objective,
                "terms": p.table.terms,
                "within_2se": p.table.agree,
                **{f"{pol}:{k}": v for pol, r in p.readings.items() for k, v in r.items()},
                **{_row_key(r): r.z for r in p.table.rows},
                **{
                    _row_key(r, "ours"): None if r.ours is None else r.ours.mean
                    for r in p.table.rows
                },
            }
            for p in result.points
        ],
        "reach": [
            {
                "policy": r.policy,
                "statistic": r.statistic,
                "authors_mean": r.authors_mean,
                "ours_low": r.low,
                "ours_high": r.high,
                "best_abs_z": r.best_abs_z,
                "best_point": r.best_point,
                "reachable": r.reachable,
            }
            for r in result.reach()
        ],
    }


def _num(value: float | None, digits: int) -> str:
    return "n/a" if value is None else f"{value:.{digits}f}"


def format_scan(result: ScanResult) -> str:
    """The scan as printed by ``gutree calibrate --scan``: each statistic's reach over the
    box, then the point agreeing most and the point of least objective."""
    lines = [
        f"calibrate (scan): {result.world}, {CELL_TEXT}; "
        f"{result.trials} trials a policy, seed {result.seed}, decision model "
        f"{result.decision_model}; {len(result.points)} points "
        f"({' x '.join(f'{name} {n}' for name, n in result.axes)})",
        f"{'policy':12s} {'statistic':22s} {'authors':>9s} {'ours: lowest':>13s} "
        f"{'highest':>9s} {'best |z|':>9s} {'at':>4s}",
    ]
    reach = result.reach()
    for r in reach:
        digits = 3 if r.statistic in ("win_rate", "attack_share") else 1
        lines.append(
            f"{r.policy:12s} {r.statistic:22s} {_num(r.authors_mean, digits):>9s} "
            f"{_num(r.low, digits):>13s} {_num(r.high, digits):>9s} "
            f"{_num(r.best_abs_z, 2):>9s} {r.best_point or '':>4}"
        )
    reachable = sum(1 for r in reach if r.reachable)
    lines.append(f"{reachable} of {len(reach)} statistics agree somewhere in the box "
                 f"(|z| <= {AGREE_Z:g} at one point or another)")  # fmt: skip
    for label, p in (("most agreeing", result.most_agreeing),
                     ("least objective", result.best_objective)):  # fmt: skip
        picked = "".join(f"; {pol} " + ",".join(f"{k}={v}" for k, v in r.items())
                         for pol, r in p.readings.items())  # fmt: skip
        value = p.table.value(result.objective)
        extra = (
            ""
            if result.objective == "sum-z2"
            else f" ({result.objective}; sum of z^2 {p.table.objective:.3f})"
        )
        lines.append(f"{label}: point {p.index} ({scales_text(p.scales)}{picked}): "
                     f"{p.table.agree} of {p.table.terms} agree, objective {value:.3f}"
                     f"{extra}")  # fmt: skip
    return "\n".join(lines)


def write_scan(result: ScanResult, out: Path) -> list[Path]:
    """Write ``scan.csv`` (a row a point), ``scan_reach.csv`` (a row a statistic) and
    ``scan.json`` under ``out``."""
    data = scan_dict(result)
    return _write_files(out, data, ((SCAN_CSV, "points"), (SCAN_REACH_CSV, "reach")), SCAN_JSON)

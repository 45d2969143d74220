"""The decision landscape of a GUT: what it decides over a grid of states, and where.

Domain-free: the caller supplies a batch of states (one per grid point) and the grid
point's settings (a mapping of factor name to value per state). :func:`landscape_rows`
decides every state under each rule in one batched call per rule and returns flat rows
(settings + per level: chosen labels, pure or mixed, the deciding side's equilibrium);
:func:`sensitivity` says which levels respond to which factors; :func:`to_csv`,
:func:`to_markdown` and :func:`plot_landscape` write the table and the figure.
The Explore grid lives in :mod:`gutree.domain.explore.gut.landscape` (docs/landscape.md).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from gutree.tree.gut import GUT

__all__ = [
    "landscape_rows",
    "plot_landscape",
    "sensitivity",
    "to_csv",
    "to_markdown",
]

Row = dict[str, Any]


def landscape_rows(
    gut: GUT,
    states: object,
    settings: Sequence[Mapping[str, Any]],
    rules: Sequence[str] = ("map", "greedy"),
) -> list[Row]:
    """Decide every state under each rule; one row per (state, rule).

    Columns: the settings, ``rule``, and per level ``L``: ``L_row``, ``L_col`` (chosen
    labels), ``L_pure`` (whether the visited unit's equilibrium is pure), ``L_x`` (the
    deciding side's equilibrium, ``;``-separated), and ``joint_probability``.
    """
    batch = len(settings)
    if batch == 0:
        raise ValueError("landscape_rows: settings must list at least one grid point")
    for rule in rules:
        if rule not in ("map", "greedy"):
            raise ValueError(f"landscape_rows: rules must be 'map' or 'greedy', got {rule!r}")
    rows: list[Row] = []
    for rule in rules:
        for point, dec in zip(settings, gut.decide(states, batch, rule), strict=True):
            row: Row = dict(point)
            row["rule"] = rule
            for step in dec.steps:
                row[f"{step.level}_row"] = step.row_choice
                row[f"{step.level}_col"] = step.col_choice
                row[f"{step.level}_pure"] = bool(step.is_pure)
                row[f"{step.level}_x"] = ";".join(f"{v:.4g}" for v in step.row_strategy)
            row["joint_probability"] = float(dec.joint_probability)
            rows.append(row)
    return rows


def sensitivity(
    rows: Sequence[Row], factors: Sequence[str], outputs: Sequence[str], by: Sequence[str] = ()
) -> list[Row]:
    """Which outputs respond to which factor, within each group of ``by`` columns.

    An output responds to factor F when two rows that differ only in F (all other
    factors and the ``by`` columns equal) have different outputs. Returns one row per
    (``by`` group, output) with, per factor, ``True``/``False``, plus ``distinct`` (number
    of distinct output values in the group) and ``mixed`` (share of rows whose matching
    ``*_pure`` column is false, when it exists).
    """
    groups: dict[tuple[Any, ...], list[Row]] = {}
    for r in rows:
        groups.setdefault(tuple(r[b] for b in by), []).append(r)
    out: list[Row] = []
    for key, members in groups.items():
        for output in outputs:
            res: Row = dict(zip(by, key, strict=True))
            res["output"] = output
            for f in factors:
                others = [g for g in factors if g != f]
                seen: dict[tuple[Any, ...], set[Any]] = {}
                for r in members:
                    seen.setdefault(tuple(r[g] for g in others), set()).add(r[output])
                res[f] = any(len(v) > 1 for v in seen.values())
            res["distinct"] = len({r[output] for r in members})
            pure_col = output.rsplit("_", 1)[0] + "_pure"
            if members and pure_col in members[0]:
                res["mixed"] = float(np.mean([not r[pure_col] for r in members]))
            out.append(res)
    return out


def _columns(rows: Sequence[Row]) -> list[str]:
    cols: list[str] = []
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    return cols


def to_csv(rows: Sequence[Row], path: str | Path | None = None) -> str:
    """CSV text of the rows (written to ``path`` if given)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=_columns(rows), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    text = buf.getvalue()
    if path is not None:
        Path(path).write_text(text)
    return text


def _cell(v: Any) -> str:
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def to_markdown(rows: Sequence[Row], columns: Sequence[str] | None = None) -> str:
    """A markdown table of the rows (all columns unless ``columns`` is given)."""
    cols = list(columns) if columns is not None else _columns(rows)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(_cell(r.get(c, "")) for c in cols) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def plot_landscape(
    rows: Sequence[Row],
    x: str,
    y: Sequence[str],
    levels: Sequence[str],
    panels: Sequence[str],
    path: str | Path,
    title: str = "",
) -> None:
    """A PNG grid: one row of panels per level, one column per distinct ``panels`` value.

    In each panel the horizontal axis is factor ``x``, the vertical axis the combinations
    of the ``y`` factors, the colour the deciding side's chosen strategy at that level,
    and a cross marks a mixed equilibrium on the visited unit.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    if not rows:
        raise ValueError("plot_landscape: no rows")
    panel_keys = sorted({tuple(r[p] for p in panels) for r in rows}, key=str)
    xs = sorted({r[x] for r in rows})
    ys = sorted({tuple(r[f] for f in y) for r in rows})
    fig, axes = plt.subplots(
        len(levels),
        len(panel_keys),
        figsize=(3.2 * len(panel_keys) + 1.5, 2.8 * len(levels)),
        squeeze=False,
    )
    tab10 = plt.get_cmap("tab10")
    palette = [tab10(i) for i in range(10)]
    for li, level in enumerate(levels):
        labels = sorted({r[f"{level}_row"] for r in rows})
        cmap = ListedColormap([palette[i % 10] for i in range(len(labels))])
        for pi, pk in enumerate(panel_keys):
            ax = axes[li][pi]
            grid, mixed = _panel_grid(rows, level, labels, pk, panels, x, y, xs, ys)
            _draw_panel(ax, grid, mixed, cmap, len(labels), xs)
            if li == 0:
                ax.set_title(", ".join(str(v) for v in pk), fontsize=8)
            if pi == 0:
                ax.set_ylabel(level, fontsize=9)
            if li == len(levels) - 1:
                ax.set_xlabel(x, fontsize=8)
        handles = [Patch(color=palette[i % 10]) for i in range(len(labels))]
        axes[li][-1].legend(
            handles, labels, fontsize=6, loc="center left", bbox_to_anchor=(1.02, 0.5)
        )
    if title:
        fig.suptitle(
            f"{title}\nvertical: {' x '.join(y)} (grid order); cross: mixed equilibrium",
            fontsize=9,
        )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _panel_grid(
    rows: Sequence[Row], level: str, labels: list[Any], key: tuple[Any, ...],
    panels: Sequence[str], x: str, y: Sequence[str], xs: list[Any], ys: list[tuple[Any, ...]],
) -> tuple[np.ndarray, list[tuple[int, int]]]:  # fmt: skip
    """One panel's grid of chosen-strategy indices (NaN: no row) and its mixed cells."""
    grid = np.full((len(ys), len(xs)), np.nan)
    mixed = []
    for r in rows:
        if tuple(r[p] for p in panels) != key:
            continue
        yi, xi = ys.index(tuple(r[f] for f in y)), xs.index(r[x])
        grid[yi, xi] = labels.index(r[f"{level}_row"])
        if not r[f"{level}_pure"]:
            mixed.append((xi, yi))
    return grid, mixed


def _draw_panel(
    ax: Any, grid: np.ndarray, mixed: list[tuple[int, int]], cmap: Any, n_labels: int,
    xs: list[Any],
) -> None:  # fmt: skip
    """Draw one panel: the grid in the level's colours, a cross on each mixed cell."""
    ax.imshow(grid, aspect="auto", cmap=cmap, vmin=-0.5, vmax=n_labels - 0.5, origin="lower",
              interpolation="nearest")  # fmt: skip
    if mixed:
        mx, my = zip(*mixed, strict=True)
        ax.scatter(mx, my, marker="x", color="black", s=12, linewidths=0.8)
    ax.set_xticks(range(len(xs)))
    ax.set_xticklabels([f"{v:.2g}" if isinstance(v, float) else str(v) for v in xs],
                       rotation=90, fontsize=6)  # fmt: skip
    ax.set_yticks([])

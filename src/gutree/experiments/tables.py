"""The paper's tables regenerated (markdown and CSV), with intervals and the paper beside.

Interval columns are written to CSV as three columns (estimate, ``_low``, ``_high``); an
unavailable value (a cost per win with no win) is an empty CSV field and ``n/a`` in
markdown.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from gutree.experiments import paper
from gutree.experiments.stats import TOO_FEW_KILLS, TOO_FEW_WINS, Interval
from gutree.experiments.summary import CellSummary
from gutree.policies import registry

#: Shown where the paper has no value, or a policy was not run.
NO_PAPER_VALUE = "–"
NOT_RUN = "not run"

Value = str | int | float | Interval | None


@dataclass(frozen=True)
class Table:
    """A titled table: header, rows of values (intervals allowed) and a note."""

    name: str
    title: str
    header: tuple[str, ...]
    rows: tuple[tuple[Value, ...], ...]
    note: str = ""
    percent: tuple[str, ...] = ()

    def _fmt(self, column: str, value: Value) -> str:
        if value is None:
            return "n/a"
        if isinstance(value, Interval):
            return value.format(0 if column in self.percent else 2, column in self.percent)
        if isinstance(value, float):
            return f"{value * 100:.0f}%" if column in self.percent else f"{value:.2f}"
        return str(value)

    def markdown(self) -> str:
        """The table as GitHub markdown, with its title and note."""
        lines = [f"### {self.title}", "", "| " + " | ".join(self.header) + " |"]
        lines.append("|" + "---|" * len(self.header))
        for row in self.rows:
            lines.append(
                "| "
                + " | ".join(self._fmt(c, v) for c, v in zip(self.header, row, strict=True))
                + " |"
            )
        if self.note:
            lines += ["", self.note]
        return "\n".join(lines) + "\n"

    def csv(self) -> str:
        """The table as CSV; each interval column becomes estimate, low, high."""
        header: list[str] = []
        for i, column in enumerate(self.header):
            if any(isinstance(row[i], Interval) for row in self.rows):
                header += [column, f"{column}_low", f"{column}_high"]
            else:
                header.append(column)
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(header)
        for row in self.rows:
            cells: list[str] = []
            for i, value in enumerate(row):
                expand = any(isinstance(r[i], Interval) for r in self.rows)
                if isinstance(value, Interval):
                    cells += [
                        "" if x is None else repr(x)
                        for x in (value.estimate, value.low, value.high)
                    ]
                elif expand:
                    cells += ["", "", ""]
                else:
                    cells.append("" if value is None else str(value))
            writer.writerow(cells)
        return out.getvalue()


def _ratio_label(e: int, a: int) -> str:
    return f"{e}v{a}"


def policy_label(policy: str) -> str:
    """The paper's name of a policy, else the registry name."""
    return paper.POLICY_LABELS.get(policy, policy)


def table_policies(present: Sequence[str]) -> list[str]:
    """Every registered explorer policy (registry order), then any other policy present."""
    names = list(registry.EXPLORER_POLICIES)
    return names + sorted({p for p in present if p not in names})


def interaction_table(summaries: Sequence[CellSummary]) -> Table:
    """Win rate per approach and ratio (ours with Wilson 95% CI, the paper's beside).

    One column pair for every registered explorer policy, run or not (``not run``), and
    ``–`` where the paper has no value."""
    cells = [s for s in summaries if s.experiment == "interaction"]
    policies = table_policies([s.policy for s in cells])
    ratios = sorted({(s.explorers, s.aliens) for s in cells}, key=lambda r: (r[0], -r[1]))
    header = ["explorers vs aliens"]
    for p in policies:
        header += [f"{policy_label(p)} WR", f"{policy_label(p)} paper"]
    rows = []
    for e, a in ratios:
        row: list[Value] = [_ratio_label(e, a)]
        for p in policies:
            match = [s for s in cells if (s.explorers, s.aliens, s.policy) == (e, a, p)]
            row.append(match[0].win_rate if match else NOT_RUN)
            ref = paper.INTERACTION_WIN_RATE.get((e, a), {}).get(p)
            row.append(NO_PAPER_VALUE if ref is None else ref)
        rows.append(tuple(row))
    pct = tuple(h for h in header if h != "explorers vs aliens")
    n = sorted({s.n for s in cells})
    return Table(
        "interaction_win_rate",
        "Win rate comparison (interaction experiment: no mountains, self aliens, complete info)",
        tuple(header),
        tuple(rows),
        note=f"Ours: wins/trials with Wilson 95% interval, {'/'.join(map(str, n))} trials a cell. "
        f"Paper: {paper.SOURCE}.",
        percent=pct,
    )


def system_utility_table(summaries: Sequence[CellSummary]) -> Table:
    """Win rate, C_se/w and C_shp/w per information model and ratio (paper's table 2)."""
    cells = [s for s in summaries if s.experiment in ("information", "mountains")]
    infos = [i for i in paper.INFO_LABELS if any(s.info == i for s in cells)]
    keys = sorted(
        {(s.explorers, s.aliens, s.mountains) for s in cells}, key=lambda k: (k[2], k[0], -k[1])
    )
    header = ["E:A", "mountains"]
    for i in infos:
        lab = paper.INFO_LABELS[i]
        header += [
            f"{lab} WR",
            f"{lab} C_se/w",
            f"{lab} C_shp/w",
            f"{lab} paper WR / C_se/w / C_shp/w",
        ]
    rows = []
    for e, a, mtn in keys:
        row: list[Value] = [f"{e}:{a}", mtn]
        for i in infos:
            match = [
                s for s in cells if (s.explorers, s.aliens, s.mountains, s.info) == (e, a, mtn, i)
            ]
            if match:
                row += [match[0].win_rate, match[0].energy_per_win, match[0].hp_per_win]
            else:
                row += [None, None, None]
            ref = paper.SYSTEM_UTILITY.get((e, a, mtn), {}).get(i)
            row.append(
                f"{ref[0] * 100:.0f}% / {ref[1]:.2f} / {ref[2]:.2f}" if ref else NO_PAPER_VALUE
            )
        rows.append(tuple(row))
    return Table(
        "system_utility",
        "System utility comparison (GUT (FC); information models)",
        tuple(header),
        tuple(rows),
        note="WR: win rate with Wilson 95% interval. C_se/w, C_shp/w: explorer team energy and HP "
        "spent over all trials of the cell / wins (as the authors computed them), with "
        "bootstrap 95% intervals; n/a when the cell has no win; "
        f"'{TOO_FEW_WINS}' when fewer than 2 trials won or a bound equals the estimate. "
        "Rows with mountains: two "
        "mountains and QMIX-style aliens. 'Learned' is beyond the paper (no paper value). "
        f"Paper: {paper.SOURCE}.",
        percent=tuple(h for h in header if h.endswith(" WR") and "paper" not in h),
    )


def cells_table(summaries: Sequence[CellSummary], name: str = "cells") -> Table:
    """Every cell: trials, wins, win rate and all costs with intervals (also for sweeps)."""
    header = (
        "cell",
        "explorers",
        "aliens",
        "policy",
        "alien_policy",
        "info",
        "mountains",
        "trials",
        "wins",
        "win_rate",
        "energy_per_win",
        "hp_per_win",
        "explorers_lost_per_kill",
        "hp_per_kill",
    )
    rows = tuple(
        (
            s.cell,
            s.explorers,
            s.aliens,
            s.policy,
            s.alien_policy,
            s.info,
            s.mountains,
            s.n,
            s.wins,
            s.win_rate,
            s.energy_per_win,
            s.hp_per_win,
            s.lost_per_kill,
            s.hp_per_kill,
        )
        for s in summaries
    )
    return Table(
        name,
        "All cells",
        header,
        rows,
        note="Win rate: Wilson 95%. Costs per win: totals / wins; per kill: totals / aliens "
        "killed; bootstrap 95% intervals (2000 resamples, seeded); n/a when the denominator is 0; "
        f"'{TOO_FEW_WINS}' ('{TOO_FEW_KILLS}') when fewer than 2 trials won (killed) or a "
        "bound equals the estimate.",
        percent=("win_rate",),
    )


def write_table(table: Table, out_dir: Path) -> tuple[Path, Path]:
    """Write ``<name>.md`` and ``<name>.csv`` under ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    md, cs = out_dir / f"{table.name}.md", out_dir / f"{table.name}.csv"
    md.write_text(table.markdown(), encoding="utf-8")
    cs.write_text(table.csv(), encoding="utf-8")
    return md, cs


def paper_tables(summaries: Sequence[CellSummary]) -> list[Table]:
    """The tables of a reproduce run (those whose cells are present) and the cell table."""
    tables = []
    if any(s.experiment == "interaction" for s in summaries):
        tables.append(interaction_table(summaries))
    if any(s.experiment in ("information", "mountains") for s in summaries):
        tables.append(system_utility_table(summaries))
    tables.append(cells_table(summaries))
    return tables

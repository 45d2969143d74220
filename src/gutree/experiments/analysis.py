"""From records to outputs: tables, figures, claims, landscape and both reports."""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from functools import partial
from pathlib import Path
from typing import Any

from gutree.domain.explore.registry import REGISTRY
from gutree.experiments import agreement as agr
from gutree.experiments.authors import authors_share_values, authors_table, compare
from gutree.experiments.backends import Backend, SharedTasks, share
from gutree.experiments.claims import Claim, all_claims
from gutree.experiments.figures import (
    agreement_figure,
    all_figures,
    attack_share_figure,
    sweep_figures,
)
from gutree.experiments.landscape import landscape_section
from gutree.experiments.replay import cell_replays
from gutree.experiments.report import Report, write_report
from gutree.experiments.runinfo import footer_lines, read_run_json
from gutree.experiments.runner import RunStats
from gutree.experiments.summary import CellSummary, summarize
from gutree.experiments.tables import Table, cells_table, paper_tables, write_table
from gutree.experiments.trial import Record

AGREEMENT_NOTE = (
    "Every value of the paper's two tables beside ours. paper inside?: yes / no = the "
    "paper's value lies inside / outside our 95% interval (Wilson for win rates, bootstrap "
    "for costs per win, bounds included); 'too few wins for an interval' = fewer than 2 won "
    "trials or a bootstrap bound equal to the estimate, so no interval to test; "
    "n/a (no win) = our cell has no win, so no cost per win; not run = no record of that cell."
)


def write_agreement(
    summaries: Sequence[CellSummary], claims: Sequence[Claim], out_dir: Path
) -> tuple[Table, list[str], list[Path]]:
    """The agreement table, its count lines, and ``agreement.{md,csv}``, ``claims.csv``,
    and the agreement figure (``figures/agreement.{png,svg}``, the last two paths)."""
    rows = agr.agreements(summaries)
    table = Table(
        "agreement",
        "Paper values against ours",
        agr.HEADER,
        tuple(agr.agreement_rows(rows)),
        note=AGREEMENT_NOTE,
    )
    notes = agr.summary_lines(rows, claims)
    tables = out_dir / "tables"
    tables.mkdir(parents=True, exist_ok=True)
    md, csv_path, claims_path = (
        tables / "agreement.md",
        tables / "agreement.csv",
        tables / "claims.csv",
    )
    md.write_text(table.markdown() + "\n" + "\n\n".join(notes) + "\n", encoding="utf-8")
    csv_path.write_text(agr.agreement_csv(rows), encoding="utf-8")
    claims_path.write_text(agr.claims_csv(claims), encoding="utf-8")
    figure = agreement_figure(rows, out_dir / "figures")
    return table, notes, [md, csv_path, claims_path, *figure]


def write_authors(records: Sequence[Record], out_dir: Path) -> tuple[Table, list[str], list[Path]]:
    """The table against the authors' records, its count line, ``authors.{md,csv}``."""
    comparison = compare(records)
    table = authors_table(comparison)
    notes = [comparison.count_line()]
    md, csv_path = write_table(table, out_dir / "tables")
    md.write_text(table.markdown() + "\n" + "\n".join(notes) + "\n", encoding="utf-8")
    return table, notes, [md, csv_path]


def world_lines(records: Sequence[Record], kind: str) -> list[str]:
    """The report's first lines after the run's: the world(s) the trials played and, for a
    reproduce run, how many of the 18 statistics of the reference cell agree with the
    authors' records (the report's section has the table)."""
    worlds = sorted({str(r["world"]) for r in records if "world" in r})
    if not worlds:
        return []
    default = " (the default world)" if worlds == [REGISTRY.default_world] else ""
    lines = [f"World: `{'`, `'.join(worlds)}`{default}; its rules and values: "
             "docs/explore-domain.md."]  # fmt: skip
    if kind == "reproduce":
        lines.append("Against the authors' records of the reference cell (25v25, GUT (FC), "
                     "QMIX-greedy, GUT (NC), the paper's decision model): "
                     f"{compare(records).count_line()}")  # fmt: skip
    return lines


def partial_note(run: dict[str, Any] | None, n_records: int) -> list[str]:
    """A line saying the run is partial, when ``run.json`` expects more trials."""
    if not run or not isinstance(run.get("trials"), int) or not run.get("cells"):
        return []
    expected = int(run["trials"]) * len(run["cells"])
    if n_records >= expected:
        return []
    return [
        f"Partial run: {n_records} of {expected} trials are stored; cells without a trial "
        "are left out and every number covers only the stored trials."
    ]


def analyse(
    records: Sequence[Record],
    out_dir: Path,
    seed: int,
    kind: str = "reproduce",
    stats: RunStats | None = None,
    replays: bool = False,
    backend: Backend | None = None,
) -> list[Path]:
    """Write ``tables/``, ``figures/``, ``report.md`` and ``report.html``; return the paths.

    ``replays``: also a replay page of one trial of each interaction cell (``replays/``,
    linked from the report; a reproduce run of the real simulator asks for them), played
    on ``backend`` (default one local process)."""
    # The decision landscape depends on no record (its figures about 2 s of this process
    # at the end of a reproduce run, measured): handed to the workers first, one of them
    # computes it while this process draws the rest; it is computed here when no worker
    # has taken it (one worker, no kept pool, Ray).
    landscape = share(backend, [partial(landscape_section, out_dir)] if kind == "reproduce" else [])
    try:
        with ThreadPoolExecutor(max_workers=1) as side:
            # The replays play their trials again in worker processes: started first, they
            # run while this process draws the tables and figures (one wait less; measured
            # on the paper's protocol, reproduce --trials 10 --workers 2: the analysis
            # about 11 s, the replays 7.6 s of them).
            pending = (
                side.submit(cell_replays, records, out_dir, backend=backend)
                if replays and kind == "reproduce"
                else None
            )
            return _analyse(records, out_dir, seed, kind, stats, pending, landscape)
    finally:
        landscape.cancel()  # not wanted after an error (a no-op once its results are in)


def _analyse(
    records: Sequence[Record],
    out_dir: Path,
    seed: int,
    kind: str,
    stats: RunStats | None,
    pending: Future[tuple[list[tuple[str, Path]], list[str]]] | None,
    landscape: SharedTasks[tuple[list[str], list[Path]]],
) -> list[Path]:
    """:func:`analyse` while the replays (``pending``, if any) are being played and the
    landscape (a reproduce run's) computed."""
    summaries = list(summarize(records, seed).values())
    tables = paper_tables(summaries) if kind == "reproduce" else [cells_table(summaries)]
    files: list[Path] = []
    for table in tables:
        files += write_table(table, out_dir / "tables")
    fig_dir = out_dir / "figures"
    figures = (
        all_figures(records, fig_dir) if kind == "reproduce" else sweep_figures(records, fig_dir)
    )
    files += figures
    n = sorted({s.n for s in summaries})
    intro = [
        f"Run: `{kind}`, root seed {seed}, {len(summaries)} cells, "
        f"{'/'.join(map(str, n))} trials a cell, {len(records)} trials in all.",
        *world_lines(records, kind),
    ]
    if stats is not None:
        intro.append(f"This invocation: {stats.line()}.")
    run = read_run_json(out_dir)
    intro += partial_note(run, len(records))
    report = Report(title=f"gutree {kind} report", intro=intro, tables=tables, figures=figures)
    report.footer = footer_lines(run)
    if kind == "reproduce":
        report.claims = all_claims(records, seed)
        report.agreement, report.agreement_notes, written = write_agreement(
            summaries, report.claims, out_dir
        )
        files += written
        report.agreement_figures = [p for p in written if p.parent.name == "figures"]
        # drawn before the wait for the replays (which may still be playing), listed after
        report.authors_figures = attack_share_figure(records, authors_share_values(), fig_dir)
        if pending is not None:
            report.replays, report.replay_notes = pending.result()
            files += [page for _, page in report.replays]
        report.authors, report.authors_notes, written = write_authors(records, out_dir)
        files += written + report.authors_figures
        ((report.landscape, report.landscape_figures),) = landscape.results()
    files += write_report(report, out_dir)
    return files

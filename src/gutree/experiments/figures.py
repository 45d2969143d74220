"""The paper's figures regenerated with matplotlib (PNG and SVG), box plots per cell.

Per-trial quantities (``metrics``): explorer average HP cost = explorer HP spent / team
size; explorers lost per alien killed and HP cost per alien killed = totals / aliens killed
of that trial (trials with no kill have no value and are left out of the box); for the
mountain scenario, the HP and energy spent per explorer and the explorers lost, over the
won trials ("per win"). A box with no value is drawn empty and labelled ``n/a``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from gutree.experiments import agreement as agr
from gutree.experiments import metrics as m
from gutree.experiments import paper
from gutree.experiments.calibration.objective import attack_share
from gutree.experiments.figure_save import save_figure
from gutree.experiments.summary import experiment_of, group_by_cell
from gutree.experiments.trial import Record
from gutree.policies import registry

PerTrial = Callable[[Record], float | None]

#: Printed under the mountain figures: what their two box labels mean.
MOUNTAIN_KEY = (
    "Int.: aliens only, no mountains (self-interested aliens).  "
    "Int.+Unint.: aliens and two mountains (QMIX-style aliens).  n: won trials."
)

QUANTITIES: dict[str, tuple[str, PerTrial]] = {
    "avg_hp": ("Explorer average HP cost", lambda r: m.per_explorer(r, m.HP)),
    "lost_per_kill": ("Explorers lost per alien killed", lambda r: m.per_kill(r, m.LOST)),
    "hp_per_kill": ("HP cost per alien killed", lambda r: m.per_kill(r, m.HP)),
}
PER_WIN: dict[str, tuple[str, PerTrial]] = {
    "hp_per_win": ("Explorer average HP cost winning a round", lambda r: m.per_explorer(r, m.HP)),
    "energy_per_win": (
        "Explorer average energy cost winning a round",
        lambda r: m.per_explorer(r, m.ENERGY),
    ),
    "lost_per_win": ("Explorers lost winning a round", lambda r: float(r[m.LOST])),
}


def _pyplot() -> object:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams["svg.hashsalt"] = "gutree"
    return plt


def _vals(rows: Sequence[Record], fn: PerTrial, wins_only: bool = False) -> list[float]:
    out = []
    for r in rows:
        if wins_only and not r[m.WON]:
            continue
        v = fn(r)
        if v is not None:
            out.append(v)
    return out


def _order(labels: Sequence[str], name: str) -> tuple[int, str]:
    """The order of ``labels`` (the registry's or the paper's), unknown names last."""
    keys = list(labels)
    return (keys.index(name) if name in keys else len(keys), name)


def tick_labels(groups: Sequence[tuple[str, Sequence[float]]]) -> list[str]:
    """A box's label with its n (the values it is drawn from) on a second line."""
    return [f"{label}\nn={len(vals)}" for label, vals in groups]


#: The face colour of a box drawn from the authors' records (ours keep matplotlib's).
AUTHORS_COLOUR = "#f4a582"


def box_panels(
    panels: Sequence[tuple[str, Sequence[tuple[str, list[float]]]]],
    ylabel: str,
    title: str,
    out_dir: Path,
    name: str,
    footnote: str = "",
    marked: frozenset[str] = frozenset(),
    ylim: tuple[float, float] | None = None,
) -> list[Path]:
    """One subplot a panel, one box a (label, values) group, its n under its label; empty
    groups say ``n/a``; ``footnote`` is printed under the panels; the boxes of the groups
    whose label is in ``marked`` are drawn hatched in :data:`AUTHORS_COLOUR`; ``ylim``, if
    given, is every panel's y range."""
    plt = _pyplot()
    boxes = max((len(groups) for _, groups in panels), default=1)
    width = max(4.0, max(2.2, 0.65 * boxes) * len(panels))  # room for each box's label and n
    fig, axes = plt.subplots(1, len(panels), figsize=(width, 4.2), squeeze=False)  # type: ignore[attr-defined]
    for ax, (panel_title, groups) in zip(axes[0], panels, strict=True):
        data = [vals if vals else [float("nan")] for _, vals in groups]
        drawn = ax.boxplot(data, tick_labels=tick_labels(groups), patch_artist=True)
        for i, ((label, vals), box) in enumerate(zip(groups, drawn["boxes"], strict=True), 1):
            if label in marked:
                box.set(facecolor=AUTHORS_COLOUR, hatch="//")
            if not vals:
                ax.text(i, 0.5, "n/a", transform=ax.get_xaxis_transform(), ha="center")
        if panel_title:
            ax.set_title(panel_title, fontsize=10)
        if ylim is not None:
            ax.set_ylim(*ylim)
        ax.tick_params(axis="x", labelrotation=45, labelsize=8)
    axes[0][0].set_ylabel(ylabel)
    fig.suptitle(title, fontsize=11)
    if footnote:
        fig.text(0.5, 0.01, footnote, ha="center", va="bottom", fontsize=7)
    # Fixed margins instead of tight_layout (one draw pass less); the saved figure is cut
    # to its drawn extent, so long labels are not clipped (figure_save).
    fig.subplots_adjust(left=0.6 / width + 0.02, right=0.98, bottom=0.31, top=0.86, wspace=0.4)
    paths = save_figure(fig, out_dir, name)
    plt.close(fig)  # type: ignore[attr-defined]
    return paths


def _by_experiment(records: Sequence[Record], experiment: str) -> dict[str, list[Record]]:
    return {c: rows for c, rows in group_by_cell(records).items() if experiment_of(c) == experiment}


def experiment_figures(records: Sequence[Record], experiment: str, out_dir: Path) -> list[Path]:
    """The three box-plot figures of ``interaction`` (boxes: policies) or ``information``
    (boxes: information models), one panel per ratio."""
    cells = _by_experiment(records, experiment)
    if not cells:
        return []
    key = "policy" if experiment == "interaction" else "info"
    labels = paper.POLICY_LABELS if key == "policy" else paper.INFO_LABELS
    order = list(registry.EXPLORER_POLICIES) if key == "policy" else list(labels)
    ratios = sorted(
        {(int(r[0]["explorers"]), int(r[0]["aliens"])) for r in cells.values()},
        key=lambda ea: (ea[0], -ea[1]),
    )
    paths: list[Path] = []
    for qname, (ylabel, fn) in QUANTITIES.items():
        panels = []
        for e, a in ratios:
            chosen = sorted(
                (
                    rows
                    for rows in cells.values()
                    if (int(rows[0]["explorers"]), int(rows[0]["aliens"])) == (e, a)
                ),
                key=lambda rows: _order(order, str(rows[0][key])),
            )
            groups = [
                (labels.get(str(rows[0][key]), str(rows[0][key])), _vals(rows, fn))
                for rows in chosen
            ]
            panels.append((f"{e}e vs {a}a", groups))
        paths += box_panels(
            panels, ylabel, f"{experiment} experiment", out_dir, f"{experiment}_{qname}"
        )
    return paths


def mountain_figures(records: Sequence[Record], out_dir: Path) -> list[Path]:
    """Per-win HP, energy and explorers lost: for each information model, 25:25 without
    mountains (Int.) beside 25:25 with mountains and QMIX-style aliens (Int.+Unint.)."""
    mountains = _by_experiment(records, "mountains")
    if not mountains:
        return []
    info_cells = _by_experiment(records, "information")
    paths: list[Path] = []
    for qname, (ylabel, fn) in PER_WIN.items():
        panels = []
        ordered = sorted(
            mountains.values(),
            key=lambda rows: _order(list(paper.INFO_LABELS), str(rows[0]["info"])),
        )
        for rows in ordered:
            e, a, info = int(rows[0]["explorers"]), int(rows[0]["aliens"]), rows[0]["info"]
            groups: list[tuple[str, list[float]]] = []
            base = [
                r
                for r in info_cells.values()
                if (int(r[0]["explorers"]), int(r[0]["aliens"]), r[0]["info"]) == (e, a, info)
            ]
            if base:
                groups.append(("Int.", _vals(base[0], fn, wins_only=True)))
            groups.append(("Int.+Unint.", _vals(rows, fn, wins_only=True)))
            panels.append((paper.INFO_LABELS.get(str(info), str(info)), groups))
        paths += box_panels(
            panels, ylabel, "25e vs 25a, mountains", out_dir, f"mountains_{qname}", MOUNTAIN_KEY
        )
    return paths


def short_labels(cell_ids: Sequence[str]) -> list[str]:
    """The parts of each cell id that differ between the cells (``20v25 gut-fc``), in
    order; the parts all share are said once in the figure's title."""
    parts = [c.split("/") for c in cell_ids]
    width = max((len(p) for p in parts), default=0)
    padded = [p + [""] * (width - len(p)) for p in parts]
    vary = [i for i in range(width) if len({p[i] for p in padded}) > 1]
    return [" ".join(p[i] for i in vary if p[i]) or "/".join(p) for p in padded]


def shared_parts(cell_ids: Sequence[str]) -> str:
    """The cell-id parts every cell shares after the experiment, e.g. ``self complete m0``."""
    parts = [c.split("/") for c in cell_ids]
    if not parts:
        return ""
    width = min(len(p) for p in parts)
    return " ".join(parts[0][i] for i in range(1, width) if len({p[i] for p in parts}) == 1)


def sweep_figures(records: Sequence[Record], out_dir: Path) -> list[Path]:
    """For a sweep: the three per-trial quantities, one box a cell, one panel in all; a box
    is labelled by what differs between the cells, the title says what they share."""
    cells = group_by_cell(records)
    labels = short_labels(list(cells))
    shared = shared_parts(list(cells))
    title = f"sweep ({shared})" if shared else "sweep"
    paths: list[Path] = []
    for qname, (ylabel, fn) in QUANTITIES.items():
        groups = [
            (label, _vals(rows, fn)) for label, rows in zip(labels, cells.values(), strict=True)
        ]
        paths += box_panels([("", groups)], ylabel, title, out_dir, f"sweep_{qname}")
    return paths


def all_figures(records: Sequence[Record], out_dir: Path) -> list[Path]:
    """Every figure the records allow (interaction, information, mountains, sweep)."""
    m.check_columns(records)
    paths = experiment_figures(records, "interaction", out_dir)
    paths += experiment_figures(records, "information", out_dir)
    paths += mountain_figures(records, out_dir)
    if _by_experiment(records, "sweep"):
        paths += sweep_figures(
            [r for r in records if experiment_of(str(r["cell"])) == "sweep"], out_dir
        )
    return paths


#: The figure of the attack share per policy and interaction cell.
ATTACK_SHARE = "attack_share"
#: The ratio of the authors' records.
AUTHORS_RATIO = (25, 25)


def authors_label(policy: str) -> str:
    """The box label of the authors' records of ``policy``."""
    return f"{paper.POLICY_LABELS.get(policy, policy)}\n(authors')"


def attack_share_groups(
    cells: Sequence[list[Record]], authors: Mapping[str, list[float]]
) -> list[tuple[str, list[float]]]:
    """One group a cell run (registry order; a decision model other than ``paper`` named
    in its label), each paper cell followed by the authors' group of its policy when
    ``authors`` has one; the authors' groups of policies not run come last."""
    order = list(registry.EXPLORER_POLICIES)
    groups: list[tuple[str, list[float]]] = []

    def key(rows: list[Record]) -> tuple[tuple[int, str], bool]:
        return _order(order, str(rows[0]["policy"])), rows[0].get(
            "decision_model", "paper"
        ) != "paper"

    for rows in sorted(cells, key=key):
        policy, model = str(rows[0]["policy"]), str(rows[0].get("decision_model", "paper"))
        label = paper.POLICY_LABELS.get(policy, policy)
        groups.append(
            (label if model == "paper" else f"{label}\n{model}", _vals(rows, attack_share))
        )
        if policy in authors and model == "paper":
            groups.append((authors_label(policy), list(authors[policy])))
    run = {str(rows[0]["policy"]) for rows in cells}
    return groups + [(authors_label(p), list(v)) for p, v in authors.items() if p not in run]


def attack_share_figure(
    records: Sequence[Record], authors: Mapping[str, list[float]], out_dir: Path
) -> list[Path]:
    """Box plots of the per-trial attack share, one box a policy, one panel an interaction
    ratio; at 25v25 the authors' values of each policy in ``authors`` beside ours, hatched.
    A policy that gave no order (``rush``) has no share: an empty box marked ``n/a``."""
    cells = _by_experiment(records, "interaction")
    ratios = {(int(r[0]["explorers"]), int(r[0]["aliens"])) for r in cells.values()}
    panels = []
    for e, a in sorted(ratios | {AUTHORS_RATIO}, key=lambda ea: (ea[0], -ea[1])):
        rows = [
            r for r in cells.values() if (int(r[0]["explorers"]), int(r[0]["aliens"])) == (e, a)
        ]
        panels.append(
            (f"{e}e vs {a}a", attack_share_groups(rows, authors if (e, a) == AUTHORS_RATIO else {}))
        )
    marked = frozenset(authors_label(p) for p in authors)
    return box_panels(
        panels, "Attack share of the orders", "interaction experiment: attack share",
        out_dir, ATTACK_SHARE, marked=marked, ylim=(-0.05, 1.05),
    )  # fmt: skip


#: The agreement figure's file stem (``figures/agreement.png``).
AGREEMENT = "agreement"
#: Marker colour of the paper's value by status: inside our interval, outside, no test.
STATUS_COLOURS = {"yes": "#1a9850", "no": "#d73027"}
NO_TEST_COLOUR = "#999999"


def _agreement_panel(ax: Any, rows: Sequence[agr.Agreement], percent: bool, title: str) -> None:
    """One statistic: a row a paper cell, ours as a dot with its 95% interval (a bar),
    the paper's value as a diamond coloured by whether it lies inside."""
    from matplotlib.ticker import MaxNLocator  # matplotlib loads lazily (_pyplot)

    scale = 100.0 if percent else 1.0
    ys = list(range(len(rows)))[::-1]
    for y, r in zip(ys, rows, strict=True):
        ours = r.ours
        if ours is not None and ours.estimate is not None:
            if ours.low is not None and ours.high is not None and not ours.note:
                ax.plot([ours.low * scale, ours.high * scale], [y, y], color="#333", lw=1.6)
            ax.plot(ours.estimate * scale, y, "o", color="#333", ms=4)
        colour = STATUS_COLOURS.get(r.status, NO_TEST_COLOUR)
        ax.plot(r.paper * scale, y, "D", color=colour, ms=5, mec="black", mew=0.4)
    ax.set_yticks(ys)
    ax.set_yticklabels([r.cell for r in rows], fontsize=7)
    ax.set_ylim(-0.7, len(rows) - 0.3)
    ax.tick_params(axis="x", labelsize=8)
    ax.xaxis.set_major_locator(MaxNLocator(5))
    ax.grid(axis="x", color="#ddd", lw=0.6)
    ax.set_title(title, fontsize=9)


def agreement_figure(rows: Sequence[agr.Agreement], out_dir: Path) -> list[Path]:
    """The paper's values against ours, cell by cell (what the report opens with): win
    rates on the left, energy and HP per win on the right; ours a dot with its 95%
    interval, the paper's a diamond, green inside our interval, red outside, grey where
    there is nothing to test (too few wins, no win, not run)."""
    plt = _pyplot()
    by_stat = {s: [r for r in rows if r.statistic == s]
               for s in (agr.WIN_RATE, agr.ENERGY_PER_WIN, agr.HP_PER_WIN)}  # fmt: skip
    n_win = max(1, len(by_stat[agr.WIN_RATE]))
    fig = plt.figure(figsize=(10.5, max(4.0, 0.2 * n_win + 1.2)))  # type: ignore[attr-defined]
    grid = fig.add_gridspec(2, 2, width_ratios=(1, 1), hspace=0.35, wspace=0.55)
    panels = (
        (grid[:, 0], agr.WIN_RATE, True, "win rate (%)"),
        (grid[0, 1], agr.ENERGY_PER_WIN, False, "energy spent per win (C_se/w)"),
        (grid[1, 1], agr.HP_PER_WIN, False, "HP spent per win (C_shp/w)"),
    )
    for where, stat, percent, title in panels:
        if by_stat[stat]:
            _agreement_panel(fig.add_subplot(where), by_stat[stat], percent, title)
    handles = [
        plt.Line2D([], [], color="#333", marker="o", ms=4, lw=1.6, label="ours, 95% interval"),  # type: ignore[attr-defined]
        *[plt.Line2D([], [], color=c, marker="D", lw=0, mec="black", mew=0.4, label=t)  # type: ignore[attr-defined]
          for c, t in ((STATUS_COLOURS["yes"], "paper, inside ours"),
                       (STATUS_COLOURS["no"], "paper, outside ours"),
                       (NO_TEST_COLOUR, "paper, nothing to test"))],
    ]  # fmt: skip
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.05), ncol=4,
               fontsize=8, frameon=False)  # fmt: skip
    fig.suptitle("The paper's values against ours, cell by cell", fontsize=11, y=0.95)
    paths = save_figure(fig, out_dir, AGREEMENT)
    plt.close(fig)  # type: ignore[attr-defined]
    return paths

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

from gutree.experiments import metrics as m
from gutree.experiments import paper
from gutree.experiments.calibration.objective import attack_share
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
    "lost_per_kill": ("Kill per alien - explorers lost", lambda r: m.per_kill(r, m.LOST)),
    "hp_per_kill": ("Kill per alien - HP cost", lambda r: m.per_kill(r, m.HP)),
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


def _save(fig: object, out_dir: Path, name: str) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / f"{name}.png", out_dir / f"{name}.svg"]
    fig.savefig(paths[0], dpi=110, metadata={"Software": None})  # type: ignore[attr-defined]
    fig.savefig(paths[1], metadata={"Date": None})  # type: ignore[attr-defined]
    return paths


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
        ax.set_title(panel_title, fontsize=10)
        if ylim is not None:
            ax.set_ylim(*ylim)
        ax.tick_params(axis="x", labelrotation=45, labelsize=8)
    axes[0][0].set_ylabel(ylabel)
    fig.suptitle(title, fontsize=11)
    if footnote:
        fig.text(0.5, 0.01, footnote, ha="center", va="bottom", fontsize=7)
    # Fixed margins instead of tight_layout: one draw pass less per figure.
    fig.subplots_adjust(left=0.6 / width + 0.02, right=0.98, bottom=0.31, top=0.86, wspace=0.4)
    paths = _save(fig, out_dir, name)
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


def sweep_figures(records: Sequence[Record], out_dir: Path) -> list[Path]:
    """For a sweep: the three per-trial quantities, one box a cell, one panel in all."""
    cells = group_by_cell(records)
    paths: list[Path] = []
    for qname, (ylabel, fn) in QUANTITIES.items():
        groups = [(c.split("/", 1)[1], _vals(rows, fn)) for c, rows in cells.items()]
        paths += box_panels([("sweep", groups)], ylabel, "sweep", out_dir, f"sweep_{qname}")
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

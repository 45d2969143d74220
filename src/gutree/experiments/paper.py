"""The paper's own numbers, embedded as data.

Source: Yang & Parasuraman, "A Game-theoretic Utility Network for Cooperative Multi-Agent
Decisions in Adversarial Environments", table "Winning Rate Comparison" and table "System
Utility Comparison" (10 trials a cell), as transcribed in ``docs/reference.md`` ("The
paper's tables").
"""

from __future__ import annotations

SOURCE = (
    "Yang & Parasuraman, GUT paper, tables 'Winning Rate Comparison' and 'System Utility "
    "Comparison' (10 trials a cell); transcribed in docs/reference.md"
)
PAPER_TRIALS = 10

#: Win rate of the interaction experiment: (explorers, aliens) -> policy -> win rate.
INTERACTION_WIN_RATE: dict[tuple[int, int], dict[str, float]] = {
    (20, 30): {"gut-nc": 0.40, "qmix-greedy": 0.50, "gut-pc": 0.50, "gut-fc": 0.70},
    (25, 25): {"gut-nc": 0.90, "qmix-greedy": 1.00, "gut-pc": 1.00, "gut-fc": 1.00},
    (30, 20): {"gut-nc": 1.00, "qmix-greedy": 1.00, "gut-pc": 1.00, "gut-fc": 1.00},
}

#: System utility: (explorers, aliens, mountains) -> info -> (win rate, C_se/w, C_shp/w).
#: The mountains row used QMIX-style aliens; the others self-interested aliens.
SYSTEM_UTILITY: dict[tuple[int, int, int], dict[str, tuple[float, float, float]]] = {
    (20, 30, 0): {
        "complete": (0.70, 1077.37, 2649.80),
        "linear": (0.30, 2367.14, 6306.90),
        "poly": (0.30, 2726.64, 6216.44),
    },
    (20, 25, 0): {
        "complete": (0.90, 818.63, 2027.98),
        "linear": (0.50, 1414.84, 3807.23),
        "poly": (0.40, 1375.83, 4824.64),
    },
    (25, 25, 0): {
        "complete": (1.00, 1211.09, 1772.00),
        "linear": (0.90, 1432.06, 2606.12),
        "poly": (0.80, 1789.15, 2949.89),
    },
    (25, 20, 0): {
        "complete": (1.00, 1414.35, 1739.78),
        "linear": (1.00, 1449.07, 1960.45),
        "poly": (1.00, 1472.46, 2177.52),
    },
    (30, 20, 0): {
        "complete": (1.00, 1608.18, 2241.09),
        "linear": (1.00, 2041.85, 2370.76),
        "poly": (1.00, 1961.86, 2271.48),
    },
    (25, 25, 2): {
        "complete": (1.00, 1443.85, 2110.91),
        "linear": (0.70, 2144.10, 3143.63),
        "poly": (0.60, 2451.37, 3742.98),
    },
}

#: Display names of the paper's approaches and information models.
POLICY_LABELS: dict[str, str] = {
    "gut-nc": "GUT (NC)",
    "qmix-greedy": "QMIX-greedy",
    "gut-pc": "GUT (PC)",
    "gut-fc": "GUT (FC)",
}
INFO_LABELS: dict[str, str] = {
    "complete": "Com",
    "linear": "Incom L",
    "poly": "Incom Poly",
    "learned": "Learned (extra)",
}

#: The paper's original figures (``paper_figures/``, from the authors' repository), by our
#: figure name.
REFERENCE_FIGURES: dict[str, str] = {
    "interaction_avg_hp": "explorer_average_hp_cost.png",
    "interaction_lost_per_kill": "kill_per_monster_explorer_lost.png",
    "interaction_hp_per_kill": "kill_per_monster_hp_cost.png",
    "information_avg_hp": "explorer_average_hp_cost_predict.png",
    "information_lost_per_kill": "kill_per_monster_explorer_lost_predict.png",
    "information_hp_per_kill": "kill_per_monster_hp_cost_predict.png",
    "mountains_hp_per_win": "explorer_average_hp_cost_m_qmix.png",
    "mountains_energy_per_win": "explorer_average_energy_cost_m_qmix.png",
    "mountains_lost_per_win": "explorer_average_lost_m_qmix.png",
}

#: Paper figure files that are byte-identical copies of another file (the authors' own
#: mislabel): ``explorer_average_hp_cost.png`` holds the "Kill Per Monster HP Cost" plot.
#: The report shows a note instead, when the bytes are indeed identical.
DUPLICATE_FIGURES: dict[str, str] = {
    "explorer_average_hp_cost.png": "kill_per_monster_hp_cost.png",
}

#: The box labels of the paper's figures, in our names. The paper's appendix figure
#: ``fig: qmix_gut`` is captioned "GUT (NC)"; the authors' trial sheets hold exactly GUT
#: (FC), QMIX and GUT (NC), the three boxes of the paper's interaction figures.
PAPER_BOX_LABELS: dict[str, str] = {
    "QMIX_GUT": "gut-nc",
    "QMIX": "qmix-greedy",
    "GUT": "gut-fc",
}

_POLICY_NOTE = (
    "Paper's box labels: "
    + ", ".join(f"{k} = {POLICY_LABELS[v]} (`{v}`)" for k, v in PAPER_BOX_LABELS.items())
    + "; the paper's figures have no GUT (PC) box. 'm' in the paper's panel titles "
    "('25e vs 25m') stands for aliens ('monsters'). n under each of our boxes: the trials "
    "with a value (a trial with no kill has no per-kill value)."
)
_INFO_NOTE = (
    "Paper's legend: Coop. Full Info. = Com (`complete`), Coop. Linear Pred. = Incom L "
    "(`linear`), Coop. Polynomial Pred. = Incom Poly (`poly`), all GUT (FC); the paper plots "
    "trials against log(M/E) with trend lines, we draw a box per ratio. Its 'Noncooperation' "
    "series has no cell in this grid; 'Learned (extra)' is beyond the paper. n under each "
    "box: the trials with a value."
)
_MOUNTAIN_NOTE = (
    "Int. = intentional adversaries only: aliens, no mountains (our information cell at "
    "25:25, self-interested aliens). Int.+Unint. = intentional and unintentional "
    "adversaries: aliens and two mountains, aliens deciding QMIX-style (the paper's "
    "setting). Paper's panels: Com., Incom. Linear, Incom. Poly. = `complete`, `linear`, "
    "`poly`. Values over won trials only; n under each box = the won trials."
)

#: The caption under each of our figures in the report (by figure-name prefix).
FIGURE_NOTES: dict[str, str] = {
    "interaction_": _POLICY_NOTE,
    "information_": _INFO_NOTE,
    "mountains_": _MOUNTAIN_NOTE,
}


def figure_note(stem: str) -> str:
    """The report's caption of figure ``stem`` ("" when it has none)."""
    return next((v for k, v in FIGURE_NOTES.items() if stem.startswith(k)), "")

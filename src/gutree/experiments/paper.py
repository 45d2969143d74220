"""The paper's own numbers, embedded as data.

Source: Yang & Parasuraman, "A Game-theoretic Utility Network for Cooperative Multi-Agent
Decisions in Adversarial Environments", table "Winning Rate Comparison" and table "System
Utility Comparison" (10 trials a cell), as transcribed in
``../shared/reference/parameters.md`` ("The paper's tables").
"""

from __future__ import annotations

SOURCE = (
    "Yang & Parasuraman, GUT paper, tables 'Winning Rate Comparison' and 'System Utility "
    "Comparison' (10 trials a cell), via shared/reference/parameters.md"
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

#: The paper's original figures (shared/reference/figures/), by our figure name.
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

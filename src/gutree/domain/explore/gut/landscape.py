"""The Explore decision landscape: the Explore GUT over a grid of states and settings.

Grid (docs/landscape.md): n = 10 explorers; m in {1, 2, 3, 4, 5, 7, 10, 15, 20} aliens
(m/n from 0.1 to 2, every band of the coefficients); explorers' and aliens' mean energy
and HP in {20, 100}; explorer-to-alien distance in {10, 60}; for each of the two utility
signs and the two ability models. Agents within a side get distinct energies (a fixed
permutation of 60-100 % of the side's level) and distinct distances, so the three
targeting rules select different agents.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from gutree.domain.explore.gut.features import explore_features
from gutree.domain.explore.gut.levels import build_explore_gut
from gutree.domain.explore.gut.summary import KnowledgeSummary, stack
from gutree.needs.config import NeedsConfig
from gutree.tree.landscape import landscape_rows, plot_landscape, sensitivity, to_csv, to_markdown

N_EXPLORERS = 10
ALIEN_COUNTS = (1, 2, 3, 4, 5, 7, 10, 15, 20)
LEVELS_2 = (20.0, 100.0)
DISTANCES = (10.0, 60.0)
FACTORS = ("m_over_n", "explorer_energy", "alien_energy", "explorer_hp", "alien_hp", "distance")
SETTINGS = ("utility_sign", "ability_model")
OUTPUTS = ("what_row", "whom_row", "how_row")


def grid_summary(
    n: int, m: int, e_energy: float, a_energy: float, e_hp: float, a_hp: float, dist: float
) -> KnowledgeSummary:
    """One grid point as a knowledge summary (deterministic layout)."""

    def spread(k: int, j: int) -> float:
        return 0.6 + 0.4 * ((5 * j + 2) % k) / max(k - 1, 1)

    explorers = [
        {
            "id": i,
            "x": 3.0 * math.cos(2 * math.pi * i / n),
            "y": 3.0 * math.sin(2 * math.pi * i / n),
            "hp": e_hp * spread(n, i),
            "energy": e_energy * spread(n, i + 3),
        }
        for i in range(n)
    ]
    aliens = []
    for j in range(m):
        theta = (j - (m - 1) / 2) * 0.25
        radius = dist * (1.0 + 0.5 * j / max(m - 1, 1))
        aliens.append(
            {
                "id": 100 + j,
                "x": radius * math.cos(theta),
                "y": radius * math.sin(theta),
                "hp": a_hp * spread(m, j + 1),
                "energy": a_energy * spread(m, j),
            }
        )
    return KnowledgeSummary.from_dict({"explorers": explorers, "aliens": aliens})


def explore_landscape(
    base: NeedsConfig | None = None, rules: Sequence[str] = ("map", "greedy")
) -> list[dict[str, Any]]:
    """Rows of the landscape for both signs and both ability models (see the module doc)."""
    base = NeedsConfig() if base is None else base
    points = list(
        itertools.product(ALIEN_COUNTS, LEVELS_2, LEVELS_2, LEVELS_2, LEVELS_2, DISTANCES)
    )
    summaries = [grid_summary(N_EXPLORERS, *p) for p in points]
    batch = stack(summaries)
    rows: list[dict[str, Any]] = []
    for sign, model in itertools.product(("minus", "plus"), ("energy", "energy-hp")):
        cfg = NeedsConfig.from_dict(
            {**base.to_dict(), "utility_sign": sign, "ability_model": model}
        )
        settings = [
            {
                "utility_sign": sign,
                "ability_model": model,
                "m_over_n": m / N_EXPLORERS,
                "explorer_energy": ee,
                "alien_energy": ae,
                "explorer_hp": eh,
                "alien_hp": ah,
                "distance": d,
            }
            for m, ee, ae, eh, ah, d in points
        ]
        feats = explore_features(batch, cfg)
        rows += landscape_rows(build_explore_gut(cfg), feats, settings, rules)
    return rows


def explore_sensitivity(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Which level responds to which factor, per sign, ability model and rule."""
    return sensitivity(rows, FACTORS, OUTPUTS, by=(*SETTINGS, "rule"))


def write_landscape(out: str | Path, base: NeedsConfig | None = None) -> dict[str, Any]:
    """Write ``landscape.csv``, ``sensitivity.csv``, ``landscape.md`` and one PNG per rule."""
    out_dir = Path(out)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = explore_landscape(base)
    sens = explore_sensitivity(rows)
    to_csv(rows, out_dir / "landscape.csv")
    to_csv(sens, out_dir / "sensitivity.csv")
    figures = []
    for rule in ("map", "greedy"):
        path = out_dir / f"landscape_{rule}.png"
        plot_landscape(
            [r for r in rows if r["rule"] == rule],
            x="m_over_n",
            y=("explorer_energy", "alien_energy", "explorer_hp", "alien_hp", "distance"),
            levels=("what", "whom", "how"),
            panels=SETTINGS,
            path=path,
            title=f"Explore GUT decisions ({rule})",
        )
        figures.append(str(path))
    md = [
        "# Explore GUT decision landscape",
        "",
        f"{len(rows)} decisions: {len(rows) // 8} grid points x 2 signs x 2 ability models "
        "x 2 rules. A factor column says whether the level's decision changes when only "
        "that factor changes; `mixed` is the share of grid points whose visited unit has a "
        "mixed equilibrium.",
        "",
        to_markdown(sens, [*SETTINGS, "rule", "output", *FACTORS, "distinct", "mixed"]),
    ]
    (out_dir / "landscape.md").write_text("\n".join(md))
    return {
        "rows": len(rows),
        "files": [
            str(out_dir / "landscape.csv"),
            str(out_dir / "sensitivity.csv"),
            str(out_dir / "landscape.md"),
            *figures,
        ],
        "sensitivity": sens,
    }

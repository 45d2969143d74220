"""Reprint the calibration figures (``docs/calibration.md``).

Scenario: 25 vs 25, no mountains, the default explorer policy (:class:`NearestExplorers`:
one team, Attack formation, one group, one round of full communication a decision; the
stand-in for GUT (FC) with complete information) against self-interested aliens. The
figures are the paper's cost-per-win definitions (authors' spreadsheets): total explorer
energy (HP) spent over all trials divided by the number of wins; plus movement steps and
hits received per explorer. Win rates are printed but never calibrated on.

Usage: ``python -m gutree.domain.explore.calibrate [n_trials]``.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.policy import NearestExplorers, SelfInterestedAliens
from gutree.domain.explore.sim import run_trial

#: The paper's GUT (FC), complete information, 25:25: energy and HP per win.
PAPER_ENERGY_PER_WIN = 1211.09
PAPER_HP_PER_WIN = 1772.00
#: The free scales before calibration: the Unity prototype's layout (start about 200 units
#: from the treasure, map 240 x 160) and a first guess of its time scale (speed 10 units/s
#: and about one attack a second at 50 frames a second).
BEFORE: dict[str, float | int] = {
    "map_width": 240.0,
    "map_height": 160.0,
    "start_x": 20.0,
    "start_y": 80.0,
    "treasure_x": 220.0,
    "treasure_y": 80.0,
    "alien_zone_x_min": 60.0,
    "alien_zone_x_max": 190.0,
    "alien_zone_margin": 15.0,
    "step_length": 0.2,
    "attack_period": 50,
}
#: The calibrated free scales (the defaults of ExploreConfig): the layout above scaled by
#: MAP_SCALE, and the step length and attack period.
MAP_SCALE = 0.7


@dataclass(frozen=True)
class Figures:
    """Cost figures of a batch of calibration trials."""

    trials: int
    wins: int
    energy_per_win: float
    hp_per_win: float
    energy_per_won_trial: float
    hp_per_won_trial: float
    moves_per_explorer: float
    hits_received_per_explorer: float
    steps_mean: float

    def line(self) -> str:
        """One printable line."""
        return (
            f"trials {self.trials:3d}  wins {self.wins:3d}  energy/win {self.energy_per_win:8.1f}"
            f"  HP/win {self.hp_per_win:8.1f}  won trials: energy {self.energy_per_won_trial:7.1f}"
            f"  HP {self.hp_per_won_trial:7.1f}  moves/explorer {self.moves_per_explorer:7.0f}"
            f"  hits received/explorer {self.hits_received_per_explorer:6.0f}"
            f"  ticks {self.steps_mean:7.0f}"
        )


def figures(config: ExploreConfig, n_trials: int = 40, seed0: int = 0) -> Figures:
    """Run ``n_trials`` trials (seeds ``seed0 ..``) and return the cost figures."""
    res = [
        run_trial(config, NearestExplorers(), SelfInterestedAliens(), seed0 + k)
        for k in range(n_trials)
    ]
    wins = sum(r.won for r in res)
    per = max(wins, 1)
    won = [r for r in res if r.won]
    n_e = config.n_explorers * n_trials
    return Figures(
        trials=n_trials,
        wins=wins,
        energy_per_win=sum(r.explorer_energy_spent for r in res) / per,
        hp_per_win=sum(r.explorer_hp_spent for r in res) / per,
        energy_per_won_trial=sum(r.explorer_energy_spent for r in won) / per,
        hp_per_won_trial=sum(r.explorer_hp_spent for r in won) / per,
        moves_per_explorer=sum(r.explorer_move_steps for r in res) / n_e,
        hits_received_per_explorer=sum(r.alien_attacks for r in res) / n_e,
        steps_mean=float(np.mean([r.steps for r in res])),
    )


def main(argv: list[str] | None = None) -> None:
    """Print the figures before and after calibration, and the paper's."""
    args = sys.argv[1:] if argv is None else argv
    n = int(args[0]) if args else 40
    print(f"paper (GUT (FC), complete, 25:25): energy/win {PAPER_ENERGY_PER_WIN}"
          f"  HP/win {PAPER_HP_PER_WIN}")  # fmt: skip
    print("before", BEFORE)
    print("      ", figures(ExploreConfig().replace(**BEFORE), n).line())
    cfg = ExploreConfig()
    after = {
        "map_scale": MAP_SCALE,
        "step_length": cfg.step_length,
        "attack_period": cfg.attack_period,
    }
    print("after ", after, figures(cfg, n).line())


if __name__ == "__main__":
    main()

"""Reprint the calibration figures (``docs/calibration.md``).

Scenario: 25 vs 25, no mountains, the paper's GUT (FC) with complete information
(``make_explorer_policy("gut-fc", info="complete")``) against self-interested aliens
(``make_alien_policy("self")``), seeds ``0 .. n - 1``. Two definitions of cost per win are
printed: the paper's (authors' spreadsheets: total explorer energy (HP) over all trials
divided by the number of wins) and the mean over won trials (the one calibrated on); plus
movement steps and hits received per explorer in won trials. Win rates are printed for
information but never calibrated on.

Only the free scales are calibrated (the paper gives no map size, time step or hit rate):
the map scale (the Unity layout below times ``map_scale``), ``step_length`` (map units an
explorer moves a tick) and ``attack_period`` (ticks between two attacks of an agent).

Usage: ``python -m gutree.experiments.calibrate [n_trials] [scale,step,period ...]``
(each extra argument is one candidate to measure besides "before" and "after").
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.contract import AlienPolicy, ExplorerPolicy
from gutree.domain.explore.sim.simulator import run_trial

#: The paper's GUT (FC), complete information, 25:25 (Com): energy and HP per win.
PAPER_ENERGY_PER_WIN = 1211.09
PAPER_HP_PER_WIN = 1772.00
#: The Unity prototype's layout at scale 1 (start about 200 units from the treasure).
LAYOUT: dict[str, float] = {
    "map_width": 240.0,
    "map_height": 160.0,
    "start_x": 20.0,
    "start_y": 80.0,
    "treasure_x": 220.0,
    "treasure_y": 80.0,
    "alien_zone_x_min": 60.0,
    "alien_zone_x_max": 190.0,
    "alien_zone_margin": 15.0,
}
#: Before: helper H4's calibration with the stand-in policy NearestExplorers
#: (map scale, step length, attack period).
BEFORE = (0.7, 0.065, 8)
#: The calibrated free scales; ExploreConfig's defaults are ``scaled(*AFTER)``.
AFTER = (0.7, 0.075, 8)


def scaled(map_scale: float, step_length: float, attack_period: int) -> dict[str, float | int]:
    """The free-scale fields of ExploreConfig for one candidate."""
    out: dict[str, float | int] = {k: round(v * map_scale, 6) for k, v in LAYOUT.items()}
    out["step_length"] = step_length
    out["attack_period"] = attack_period
    return out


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
            f"trials {self.trials:3d}  wins {self.wins:3d}  paper def. energy/win "
            f"{self.energy_per_win:7.1f} HP/win {self.hp_per_win:7.1f} | won trials: energy "
            f"{self.energy_per_won_trial:7.1f}  HP {self.hp_per_won_trial:7.1f}  moves/explorer "
            f"{self.moves_per_explorer:6.0f}  hits received/explorer "
            f"{self.hits_received_per_explorer:5.0f}  ticks {self.steps_mean:6.0f}"
        )


Factory = Callable[[], tuple[ExplorerPolicy, AlienPolicy]]


def gut_fc_complete() -> tuple[ExplorerPolicy, AlienPolicy]:
    """GUT (FC), complete information, vs self-interested aliens: the calibration teams.

    ``gutree.policies`` sits below the domain layer; it is imported here, at run time
    only, because this script is the one place of the domain that plays the real policy.
    """
    from gutree.policies import make_alien_policy, make_explorer_policy

    return make_explorer_policy("gut-fc", info="complete"), make_alien_policy("self")


def figures(
    config: ExploreConfig, n_trials: int = 40, seed0: int = 0, teams: Factory = gut_fc_complete
) -> Figures:
    """Run ``n_trials`` trials (seeds ``seed0 ..``) and return the cost figures."""
    res = [run_trial(config, *teams(), seed0 + k) for k in range(n_trials)]
    won = [r for r in res if r.won]
    per = max(len(won), 1)
    n_e = config.n_explorers * per
    return Figures(
        trials=n_trials,
        wins=len(won),
        energy_per_win=sum(r.explorer_energy_spent for r in res) / per,
        hp_per_win=sum(r.explorer_hp_spent for r in res) / per,
        energy_per_won_trial=sum(r.explorer_energy_spent for r in won) / per,
        hp_per_won_trial=sum(r.explorer_hp_spent for r in won) / per,
        moves_per_explorer=sum(r.explorer_move_steps for r in won) / n_e,
        hits_received_per_explorer=sum(r.alien_attacks for r in won) / n_e,
        steps_mean=float(np.mean([r.steps for r in won])) if won else 0.0,
    )


def _parse(arg: str) -> tuple[float, float, int]:
    scale, step, period = arg.split(",")
    return float(scale), float(step), int(period)


def main(argv: list[str] | None = None) -> None:
    """Print the figures before and after calibration (and of any extra candidate)."""
    args = sys.argv[1:] if argv is None else argv
    n = int(args[0]) if args else 40
    print(f"paper (GUT (FC), complete, 25:25 Com): energy/win {PAPER_ENERGY_PER_WIN}"
          f"  HP/win {PAPER_HP_PER_WIN}")  # fmt: skip
    base = ExploreConfig()
    candidates = [("before", BEFORE), ("after", AFTER)]
    candidates += [("cand", _parse(a)) for a in args[1:]]
    for label, cand in candidates:
        cfg = base.replace(**scaled(*cand))
        print(f"{label:6s} scale {cand[0]} step {cand[1]} period {cand[2]}  "
              f"{figures(cfg, n).line()}", flush=True)  # fmt: skip


if __name__ == "__main__":
    main()

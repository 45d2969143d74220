"""`TrialResult`: the frozen outcome of one Explore trial.

Everything the paper's tables and figures need per trial: the outcome, energy and HP
spent by each side (the system costs behind C_se/w and C_shp/w), explorers lost and
aliens killed (kill-per-alien costs), decisions and communication rounds. Aggregation
over trials (costs per win, ratios) belongs to ``gutree.experiments``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass


@dataclass(frozen=True)
class TrialResult:
    """Outcome and costs of one trial (all sums over the whole side).

    Attributes
    ----------
    won : bool
        A living explorer came within ``circling_radius`` of the treasure.
    steps : int
        Ticks simulated (the win tick, the tick the last explorer died, or the step limit).
    timed_out : bool
        The trial hit ``step_limit`` (a loss).
    n_explorers, n_aliens : int
        Team sizes.
    explorer_energy_spent, alien_energy_spent : float
        Energy spent (movement + communication + attacks), percentage points summed over
        the side.
    explorer_hp_spent, alien_hp_spent : float
        HP lost, summed over the side (capped at each agent's initial HP).
    explorers_lost, aliens_killed : int
        Deaths on each side.
    explorer_move_steps, alien_move_steps : float
        Movement steps (a full ``step_length`` move counts 1).
    explorer_attacks, alien_attacks : int
        Attacks made (= hits received by the other side).
    decisions : int
        Explorer-policy calls (Algorithm 1 decisions).
    alien_decisions : int
        Alien-policy calls.
    communication_rounds : int
        Communication rounds summed over explorers and decisions.
    explorers_alive, aliens_alive : int
        Survivors at the end.
    explorer_mean_energy, explorer_mean_hp : float
        Mean energy and HP of the surviving explorers at the end (0 if none).
    attack_orders, defend_orders : int
        Orders that gave a living explorer a target, by its formation (Attack, Defend),
        summed over the explorers' decision events (a team decision counts each member):
        attack share = attack_orders / (attack_orders + defend_orders), the statistic of
        the authors' records.
    disengaged_at : int
        Tick at which the team disengaged (``ExploreConfig.disengage``), -1 if never.
    world : str
        The declared world the trial's config was made from (``ExploreConfig.world``,
        e.g. ``explore_v1``; ``run.json`` lists what the config changed from it).
    policy, alien_policy : str
        Names of the policies that played.
    """

    won: bool
    steps: int
    timed_out: bool
    n_explorers: int
    n_aliens: int
    explorer_energy_spent: float
    alien_energy_spent: float
    explorer_hp_spent: float
    alien_hp_spent: float
    explorers_lost: int
    aliens_killed: int
    explorer_move_steps: float
    alien_move_steps: float
    explorer_attacks: int
    alien_attacks: int
    decisions: int
    alien_decisions: int
    communication_rounds: int
    explorers_alive: int
    aliens_alive: int
    explorer_mean_energy: float
    explorer_mean_hp: float
    attack_orders: int
    defend_orders: int
    disengaged_at: int
    world: str
    policy: str
    alien_policy: str

    def to_record(self) -> dict[str, bool | int | float | str]:
        """Return the fields as a flat dict of plain Python scalars (snake_case keys)."""
        out: dict[str, bool | int | float | str] = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool):
                out[f.name] = bool(value)
            elif isinstance(value, int):
                out[f.name] = int(value)
            elif isinstance(value, float):
                out[f.name] = float(value)
            else:
                out[f.name] = str(value)
        return out

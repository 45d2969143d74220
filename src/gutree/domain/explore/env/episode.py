"""What the env reports at an episode's end: the outcome, why it ended, and the costs.

:func:`episode_info` is added to every agent's ``info`` in the step where the last agents
leave play (``docs/env.md``). Its values come from the simulator's
:class:`~gutree.domain.explore.sim.result.TrialResult` (same names, same units).
"""

from __future__ import annotations

from typing import Any

from gutree.domain.explore.sim.simulator import Simulator

#: Why an episode ended: the trial's own ends, then the env's.
REASONS = ("treasure", "all dead", "out of energy", "step limit", "max cycles", "no agents")
#: The :class:`~gutree.domain.explore.sim.result.TrialResult` fields copied into the info.
COST_FIELDS = (
    "steps",
    "explorer_energy_spent",
    "explorer_hp_spent",
    "alien_energy_spent",
    "alien_hp_spent",
    "explorers_lost",
    "aliens_killed",
)


def end_reason(sim: Simulator, max_cycles_reached: bool) -> str:
    """Why the episode ended (one of :data:`REASONS`).

    ``"treasure"``: the explorers won; ``"all dead"``: no explorer is alive;
    ``"out of energy"``: explorers are alive but none has energy left (the treasure is
    out of reach for good); ``"step limit"``: the trial hit ``step_limit``; then the
    env's own ends while the trial goes on: ``"max cycles"`` (``max_cycles`` env steps)
    and ``"no agents"`` (every learning agent is dead, e.g. all the aliens with
    ``learnable="aliens"``).
    """
    if sim.done:
        r = sim.result()
        if r.won:
            return "treasure"
        if r.timed_out:
            return "step limit"
        return "all dead" if r.explorers_alive == 0 else "out of energy"
    return "max cycles" if max_cycles_reached else "no agents"


def episode_info(sim: Simulator, max_cycles_reached: bool) -> dict[str, Any]:
    """``won`` (the explorers reached the treasure), ``reason`` (:func:`end_reason`)
    and the :data:`COST_FIELDS` of the trial so far, as plain Python scalars."""
    record = sim.result().to_record()
    info: dict[str, Any] = {"won": bool(record["won"]),
                            "reason": end_reason(sim, max_cycles_reached)}  # fmt: skip
    info.update((name, record[name]) for name in COST_FIELDS)
    return info


__all__ = ["COST_FIELDS", "REASONS", "end_reason", "episode_info"]

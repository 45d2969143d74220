"""Where the explorers' HP goes and where they die: the anatomy of an Explore fight.

Runs trials of one cell tick by tick through :class:`gutree.domain.explore.Simulator` and
files every HP point an explorer loses, and every death, under what the explorer was doing
at the start of that tick:

- ``retreat``: ordered to RETREAT (a safety-unmet explorer heading back to the start);
- ``in_range``: ADVANCE with a living target within its attack range (it is fighting);
- ``approaching``: ADVANCE with a living target out of range (closing in on its slot);
- ``no_target``: ADVANCE with no living target (patrolling, or the team disengaged);
- ``hold``: HOLD.

It also reports, per tick with at least one engaged explorer, how many explorers had a
living target (``engaged``), how many of them had it within range (``hitting``), how many
distinct aliens they targeted, and how many aliens had their explorer target within range.
The HP filed sums to the trial's ``explorer_hp_spent`` and the deaths to its
``explorers_lost`` (tested).

Run: ``python examples/fight_anatomy.py --policy gut-fc --trials 10`` (``--json`` for the
numbers; ``--decision-model authors-code`` plays the GUT policies as the authors' code).
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field

import numpy as np

from gutree.domain.explore import ADVANCE, HOLD, RETREAT, ExploreConfig, Simulator
from gutree.domain.explore.sim.params import attack_reaches
from gutree.errors import GutreeError
from gutree.experiments.seeds import MAX_ROOT_SEED, trial_rng, trial_seed
from gutree.limits import MAX_ALIENS, MAX_EXPLORERS
from gutree.policies import (
    ALIEN_POLICIES,
    EXPLORER_POLICIES,
    make_alien_policy,
    make_explorer_policy,
)

STATES = ("retreat", "in_range", "approaching", "no_target", "hold")
GUT_POLICIES = ("gut-nc", "gut-pc", "gut-fc")


@dataclass
class Anatomy:
    """Totals over the trials (divide by ``trials`` for per-trial means)."""

    trials: int = 0
    hp_lost: dict[str, float] = field(default_factory=lambda: dict.fromkeys(STATES, 0.0))
    deaths: dict[str, int] = field(default_factory=lambda: dict.fromkeys(STATES, 0))
    explorer_hp_spent: float = 0.0
    explorers_lost: int = 0
    fight_ticks: int = 0
    engaged: float = 0.0
    hitting: float = 0.0
    targets: float = 0.0
    aliens_hitting: float = 0.0

    def summary(self) -> dict[str, object]:
        """Per-trial means, and per-fight-tick means of the crowd figures."""
        n, t = max(self.trials, 1), max(self.fight_ticks, 1)
        return {
            "trials": self.trials,
            "hp_lost_per_trial": {k: round(v / n, 1) for k, v in self.hp_lost.items()},
            "deaths_per_trial": {k: round(v / n, 2) for k, v in self.deaths.items()},
            "explorer_hp_spent_per_trial": round(self.explorer_hp_spent / n, 1),
            "explorers_lost_per_trial": round(self.explorers_lost / n, 2),
            "per_fight_tick": {
                "engaged": round(self.engaged / t, 2),
                "hitting": round(self.hitting / t, 2),
                "targets": round(self.targets / t, 2),
                "aliens_hitting": round(self.aliens_hitting / t, 2),
            },
        }


def _states(sim: Simulator) -> tuple[list[str], np.ndarray, np.ndarray]:
    """Each explorer's state at the start of a tick, and who is engaged / hitting."""
    s, cfg = sim.state, sim.config
    n_e = cfg.n_explorers
    reach = attack_reaches(cfg)["explorer_reach"]
    target = s.target[:n_e]
    has = (target >= 0) & s.alive[n_e + np.maximum(target, 0)]
    gap = np.hypot(*(s.pos[:n_e] - s.pos[n_e + np.maximum(target, 0)]).T)
    hitting = has & (gap <= reach)
    states = []
    for i in range(n_e):
        if s.move[i] == RETREAT:
            states.append("retreat")
        elif s.move[i] == HOLD:
            states.append("hold")
        elif s.move[i] == ADVANCE and hitting[i]:
            states.append("in_range")
        elif has[i]:
            states.append("approaching")
        else:
            states.append("no_target")
    return states, has & s.alive[:n_e] & (s.move[:n_e] == ADVANCE), hitting


def _aliens_hitting(sim: Simulator) -> int:
    s, cfg = sim.state, sim.config
    n_e = cfg.n_explorers
    reach = attack_reaches(cfg)["alien_reach"]
    t = s.target[n_e:]
    ok = s.alive[n_e:] & (t >= 0)
    ok &= s.alive[np.maximum(t, 0)]
    gap = np.hypot(*(s.pos[n_e:] - s.pos[np.maximum(t, 0)]).T)
    return int((ok & (gap <= reach)).sum())


def run_anatomy(
    config: ExploreConfig,
    policy: str,
    trials: int,
    seed: int,
    alien_policy: str = "self",
    decision_model: str = "paper",
) -> Anatomy:
    """The anatomy of ``trials`` trials of one cell (trial t's Generator from
    :func:`~gutree.experiments.seeds.trial_seed` of ``seed``)."""
    out = Anatomy()
    n_e = config.n_explorers
    cell = f"anatomy/{n_e}v{config.n_aliens}/{policy}/{alien_policy}"
    for t in range(trials):
        options = {"decision_model": decision_model} if policy in GUT_POLICIES else {}
        sim = Simulator(
            config,
            make_explorer_policy(policy, **options),
            make_alien_policy(alien_policy),
            trial_rng(trial_seed(seed, cell, t)),
        )
        s = sim.state
        while not sim.done:
            states, engaged, hitting = _states(sim)
            if engaged.any():
                out.fight_ticks += 1
                out.engaged += float(engaged.sum())
                out.hitting += float((hitting & engaged).sum())
                out.targets += float(np.unique(s.target[:n_e][engaged]).size)
                out.aliens_hitting += float(_aliens_hitting(sim))
            hp0, alive0 = s.hp[:n_e].copy(), s.alive[:n_e].copy()
            sim.step(1)
            lost = hp0 - s.hp[:n_e]
            for i in np.flatnonzero(lost > 0.0):
                out.hp_lost[states[i]] += float(lost[i])
                if alive0[i] and not s.alive[i]:
                    out.deaths[states[i]] += 1
        result = sim.result()
        out.trials += 1
        out.explorer_hp_spent += result.explorer_hp_spent
        out.explorers_lost += result.explorers_lost
    return out


def main(argv: list[str] | None = None) -> int:
    """The command line (module docstring)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--policy", default="gut-fc", choices=list(EXPLORER_POLICIES))
    ap.add_argument("--alien-policy", default="self", choices=list(ALIEN_POLICIES))
    ap.add_argument("--explorers", type=int, default=25)
    ap.add_argument("--aliens", type=int, default=25)
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--decision-model", default="paper", choices=("paper", "authors-code"))
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    if args.trials < 1:
        ap.error(f"--trials: must be >= 1, got {args.trials}")
    if not 0 <= args.seed <= MAX_ROOT_SEED:
        ap.error(f"--seed: must be an integer in [0, {MAX_ROOT_SEED}], got {args.seed}")
    teams = (("--explorers", args.explorers, MAX_EXPLORERS), ("--aliens", args.aliens, MAX_ALIENS))
    for flag, value, most in teams:
        if not 1 <= value <= most:
            ap.error(f"{flag}: must be an integer in [1, {most}], got {value}")
    try:
        config = ExploreConfig(n_explorers=args.explorers, n_aliens=args.aliens)
        summary = run_anatomy(
            config, args.policy, args.trials, args.seed, args.alien_policy, args.decision_model
        ).summary()
    except GutreeError as err:
        ap.error(str(err))
    if args.json:
        print(json.dumps({"policy": args.policy, **summary}))
        return 0
    print(f"{args.policy} at {args.explorers}v{args.aliens}, {args.trials} trials")
    for key, value in summary.items():
        print(f"  {key}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

__all__ = ["STATES", "Anatomy", "run_anatomy"]

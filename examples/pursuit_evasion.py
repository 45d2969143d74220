"""A second domain for the GUT: two pursuers against one evader (pursuit-evasion).

The authors later applied GUT to pursuit-evasion; this example builds a small 2-level GUT
for it with the public API of ``gutree.tree`` alone, from simple geometry:

- level 1 ``approach``: the pursuers go ``Direct`` (straight at the evader) or ``Flank``
  (a longer path that cuts off its escape) against the evader's ``Run``
  (straight away) or ``Hide`` (make for the nearest cover);
- level 2 ``commit``: how many pursuers commit to the chase, ``One`` (the other blocks the
  open lane) or ``Two`` (both chase, at a cost), against the evader breaking ``Left``
  (towards the cover) or ``Right`` (open ground).

Payoffs are the pursuers' capture probability (minus a commitment cost at level 2). A
chase over gap ``d`` at closing speed ``v`` takes ``t = d / v``; it succeeds within the
time horizon ``H`` with probability ``exp(-t / H)``. The level-2 units depend on the
level-1 situation: after ``Direct`` the pursuers are closer but bunched, after ``Flank``
they are farther but spread; after ``Hide`` the evader is next to its cover.

Run: ``python examples/pursuit_evasion.py`` (add ``--json`` for the JSON record).
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gutree.tree import GUT, Level, check_tree

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

DIRECT, FLANK = 0, 1  # pursuers, level 1
RUN, HIDE = 0, 1  # evader, level 1
ONE, TWO = 0, 1  # pursuers, level 2
LEFT, RIGHT = 0, 1  # evader, level 2 (the cover is on the left)


@dataclass(frozen=True)
class Scenes:
    """A batch of B pursuit-evasion scenes (all arrays of shape ``(B,)``)."""

    distance: FloatArray  # pursuers' centroid to the evader (m)
    cover: FloatArray  # evader to its nearest cover (m)
    pursuer_speed: FloatArray  # m/s
    evader_speed: FloatArray  # m/s
    horizon: FloatArray  # time the pursuers can afford (s)
    commit_cost: FloatArray  # cost of committing the second pursuer (capture-probability units)

    @property
    def size(self) -> int:
        return int(self.distance.shape[0])


def chase(gap: FloatArray, closing: FloatArray, horizon: FloatArray) -> FloatArray:
    """Probability that a chase over ``gap`` at speed ``closing`` ends within ``horizon``."""
    t = gap / np.maximum(closing, 1e-6)
    return np.exp(-t / horizon)


def approach_utility(states: object, batch_size: int, paths: IntArray) -> FloatArray:
    """Level 1: capture probability of each (approach, evader response)."""
    s = _scenes(states, batch_size)
    d, c, vp, ve, h = s.distance, s.cover, s.pursuer_speed, s.evader_speed, s.horizon
    out = np.empty((batch_size, paths.shape[0], 2, 2))
    # Direct vs Run: a tail chase at the speed difference.
    out[:, :, DIRECT, RUN] = chase(d, vp - ve, h)[:, None]
    # Flank vs Run: a 60% longer path, but it cuts the escape off (30% of its speed left).
    out[:, :, FLANK, RUN] = chase(1.6 * d, vp - 0.3 * ve, h)[:, None]
    # Direct vs Hide: if the evader reaches cover first, the pursuers must search (0.3).
    reach = 1.0 / (1.0 + np.exp(-(d / vp - c / ve)))  # P(evader reaches cover first)
    out[:, :, DIRECT, HIDE] = ((1 - reach) * chase(d, vp, h) + reach * 0.3)[:, None]
    # Flank vs Hide: slower to arrive, and a hidden evader sees the flank coming (search 0.25).
    reach_f = 1.0 / (1.0 + np.exp(-(1.6 * d / vp - c / ve)))
    out[:, :, FLANK, HIDE] = ((1 - reach_f) * chase(1.6 * d, vp, h) + reach_f * 0.25)[:, None]
    return out


def commit_utility(states: object, batch_size: int, paths: IntArray) -> FloatArray:
    """Level 2: capture probability minus commitment cost, given the level-1 situation."""
    s = _scenes(states, batch_size)
    approach, response = paths[:, 0, 0], paths[:, 0, 1]  # (U,)
    d, vp, ve, h = (a[:, None] for a in (s.distance, s.pursuer_speed, s.evader_speed, s.horizon))
    c, cost = s.cover[:, None], s.commit_cost[:, None]
    direct = approach[None, :] == DIRECT
    hide = response[None, :] == HIDE
    gap = np.where(direct, 0.4, 0.6) * d  # the approach phase closed part of the gap
    gap = np.where(hide, np.minimum(gap + 0.5 * c, d), gap)  # hiding evader sits near cover
    spread = np.where(direct, 0.2, 0.8) * d  # lateral spread of the two pursuers
    solo = chase(gap, vp - ve, h)  # one pursuer chasing
    cover_factor = np.where(hide, 0.5, 0.7)  # breaking towards cover helps the evader
    block = chase(spread, vp, h)  # the holding pursuer intercepts in the open lane
    out = np.empty((batch_size, paths.shape[0], 2, 2))
    out[:, :, ONE, LEFT] = solo * cover_factor
    out[:, :, ONE, RIGHT] = 1 - (1 - solo) * (1 - block)
    pair = 1 - (1 - solo) ** 2
    out[:, :, TWO, LEFT] = pair * cover_factor - cost
    out[:, :, TWO, RIGHT] = pair - cost
    return out


def _scenes(states: object, batch_size: int) -> Scenes:
    if not isinstance(states, Scenes) or states.size != batch_size:
        raise ValueError(f"states: must be Scenes of size {batch_size}, got {states!r}")
    return states


def build_gut() -> GUT:
    """The 2-level pursuit-evasion GUT (1 + 2*2 = 5 units)."""
    return GUT(
        [
            Level("approach", ("Direct", "Flank"), ("Run", "Hide"), approach_utility),
            Level("commit", ("One", "Two"), ("Left", "Right"), commit_utility),
        ]
    )


def example_scenes() -> Scenes:
    """Three scenes: far evader near cover, close evader in the open (printed), a fast evader."""
    return Scenes(
        distance=np.array([30.0, 12.0, 20.0]),
        cover=np.array([8.0, 14.0, 15.0]),
        pursuer_speed=np.array([4.0, 4.0, 4.0]),
        evader_speed=np.array([3.0, 2.5, 3.6]),
        horizon=np.array([20.0, 20.0, 20.0]),
        commit_cost=np.array([0.05, 0.05, 0.05]),
    )


def main(argv: list[str]) -> int:
    gut = build_gut()
    scenes = example_scenes()
    check_tree(gut, states=scenes, batch_size=scenes.size)
    decisions = gut.decide(scenes, scenes.size, rule="map")
    if "--json" in argv:
        print(json.dumps([d.to_dict() for d in decisions], indent=2))
        return 0
    print(f"pursuit-evasion GUT: {gut.node_count()} units, {scenes.size} scenes\n")
    print(decisions[1].explain())
    print()
    greedy = gut.decide(scenes, scenes.size, rule="greedy")
    for n, (d, g) in enumerate(zip(decisions, greedy, strict=True)):
        print(
            f"scene {n}: MAP {' / '.join(d.row_choices)} (p={d.joint_probability:.3f}); "
            f"greedy {' / '.join(g.row_choices)} (p={g.joint_probability:.3f})"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

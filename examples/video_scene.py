"""The authors' video scene, replayed: 25 explorers (GUT (FC)) against one cluster of 10
aliens midway on the route, with the video's measures beside ours.

The video (``docs/reference.md``; ``../shared`` facts 1-8 in ``docs/explore-domain.md``)
shows a demonstration, not a cell of the paper: 25 explorers walk into one cluster of 10
aliens spaced about 2.8 patrol spacings apart, fight about one alien at a time in a
shallow band, re-form the patrol between fights, lose no explorer and kill about 4 aliens,
and the aliens they leave behind stay at their posts. This script lays that scene in a
world (default explore_v2) with :meth:`Simulator.place_agents`, plays it tick by tick and
measures:

- ``engaged_at_once``: per tick with a fight, the living aliens within 3 patrol spacings
  of the nearest living explorer (the video: usually one, sometimes two); the median and
  the largest;
- ``fight_spacing_ratio``: the median distance from a living explorer to its nearest
  living teammate in ticks with a fight, over the same in ticks without (the video:
  0.6-0.8);
- ``explorers_lost``, ``aliens_killed`` (the video: 0 and about 4);
- ``largest_excursion``: the farthest any alien ever is from its post, in patrol spacings
  (the video: aliens stay where they are; 0 means no alien ever left its post).

Run: ``python examples/video_scene.py [--world explore_v2] [--seed 1] [--gif scene.gif]
[--json]``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from gutree.domain.explore import ExploreConfig, Simulator
from gutree.errors import GutreeError
from gutree.policies import make_alien_policy, make_explorer_policy

#: The video's figures (docs/explore-domain.md, facts 1, 5, 6, 8).
VIDEO = {
    "engaged_at_once": "1 (sometimes 2)",
    "fight_spacing_ratio": "0.6-0.8",
    "explorers_lost": "0",
    "aliens_killed": "about 4",
    "largest_excursion": "0 (aliens stay at their posts)",
}
#: Rows of the alien cluster (a hexagonal patch of 3 + 4 + 3) and its spacing in patrol
#: spacings (video fact 3).
CLUSTER_ROWS, CLUSTER_SPACING = (3, 4, 3), 2.8
WORLDS = ("explore_v0", "explore_v1", "explore_v2")


def cluster(config: ExploreConfig) -> np.ndarray:
    """Ten alien posts in a hexagonal patch centred midway between start and treasure."""
    gap = CLUSTER_SPACING * config.formation_spacing
    cx = 0.5 * (config.start_x + config.treasure_x)
    cy = 0.5 * (config.start_y + config.treasure_y)
    posts = []
    for r, count in enumerate(CLUSTER_ROWS):
        x = cx + (r - 1) * gap * math.sqrt(3.0) / 2.0
        for k in range(count):
            posts.append((x, cy + (k - (count - 1) / 2.0) * gap))
    return np.asarray(posts, dtype=np.float64)


def _nearest_gap(pos: np.ndarray) -> float:
    if pos.shape[0] < 2:
        return float("nan")
    d = np.hypot(pos[:, None, 0] - pos[None, :, 0], pos[:, None, 1] - pos[None, :, 1])
    np.fill_diagonal(d, np.inf)
    return float(np.median(d.min(axis=1)))


def play(world: str, seed: int, trace_every: int = 0) -> tuple[dict[str, Any], Simulator]:
    """Play the scene; return the measures and the finished simulator."""
    if world not in WORLDS:
        raise GutreeError(f"--world: must be one of {', '.join(WORLDS)}, got {world!r}")
    build = getattr(ExploreConfig, world)
    config = build(n_explorers=25, n_aliens=len(cluster(build())))
    sim = Simulator(config, make_explorer_policy("gut-fc"), make_alien_policy("self"), seed,
                    trace_every)  # fmt: skip
    posts = cluster(config)
    sim.place_agents(aliens=posts)
    n_e, spacing = config.n_explorers, config.formation_spacing
    engaged, fight_gap, walk_gap, excursion = [], [], [], 0.0
    while not sim.done:
        sim.step(1)
        s = sim.state
        live_e = np.flatnonzero(s.alive[:n_e])
        live_a = np.flatnonzero(s.alive[n_e:])
        excursion = max(excursion, float(np.hypot(*(s.pos[n_e:] - posts).T).max()))
        if live_e.size == 0:
            continue
        fighting = bool(np.any(s.target[live_e] >= 0))
        gap = _nearest_gap(s.pos[live_e])
        (fight_gap if fighting else walk_gap).append(gap)
        if fighting and live_a.size:
            e, a = s.pos[live_e], s.pos[n_e + live_a]
            d = np.hypot(e[:, None, 0] - a[None, :, 0], e[:, None, 1] - a[None, :, 1])
            engaged.append(int((d.min(axis=0) <= 3 * spacing).sum()))
    result = sim.result()
    ratio = float(np.median(fight_gap) / np.median(walk_gap)) if fight_gap and walk_gap else None
    measures = {
        "world": world,
        "seed": seed,
        "engaged_at_once": {
            "median": float(np.median(engaged)) if engaged else 0.0,
            "largest": int(max(engaged)) if engaged else 0,
        },
        "fight_spacing_ratio": ratio,
        "explorers_lost": result.explorers_lost,
        "aliens_killed": result.aliens_killed,
        "largest_excursion": excursion / spacing,
        "won": result.won,
        "ticks": result.steps,
    }
    return measures, sim


def table(rows: list[dict[str, Any]]) -> str:
    """A markdown table: the video's figure beside each world's."""
    head = "| measure | video | " + " | ".join(r["world"] for r in rows) + " |"
    lines = [head, "|---" * (2 + len(rows)) + "|"]
    for key, video in VIDEO.items():
        cells = []
        for r in rows:
            v = r[key]
            if isinstance(v, dict):
                cells.append(f"{v['median']:g} (at most {v['largest']})")
            elif isinstance(v, float):
                cells.append(f"{v:.2f}")
            else:
                cells.append("n/a" if v is None else str(v))
        lines.append(f"| {key} | {video} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", action="append", help="explore_v0, explore_v1 or explore_v2 "
                    "(repeat for several; default explore_v2)")  # fmt: skip
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--gif", type=Path, help="write a replay GIF of the first world's scene")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    try:
        if args.seed < 0:
            raise GutreeError(f"--seed: must be >= 0, got {args.seed}")
        if args.gif is not None and not args.gif.parent.is_dir():
            raise GutreeError(f"--gif: no such directory: {args.gif.parent}")
        rows = []
        for k, world in enumerate(args.world or ["explore_v2"]):
            measures, sim = play(world, args.seed, trace_every=10 if args.gif and k == 0 else 0)
            rows.append(measures)
            if args.gif and k == 0:
                from gutree.render import render_replay

                trace = sim.trace()
                assert trace is not None
                render_replay(trace, args.gif)
    except GutreeError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(json.dumps(rows, indent=2) if args.json else table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())

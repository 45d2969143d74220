"""Swarm scale: gutree (raw and gut-fc) vs MAgent2 battle, 25 to 5,000 agents a side.

Run: ``.venv/bin/python benchmarks/bench_scale.py [--sizes 25,100,250,1000,5000]
[--ticks K] [--rounds 3] [--seconds 1.0] [--trial-seconds 10] [--world NAME]
[--quick] [--out DIR]``

Engines, all at the same agent counts ``n`` per side:

- ``gutree raw``: :class:`Simulator` with the default policies (NearestExplorers vs
  SelfInterestedAliens), as ``bench_sim.py`` runs "raw"; world steps = simulator ticks.
- ``gutree gut-fc``: the ``gut-fc`` explorers (``complete`` information) vs the ``self``
  aliens, built as ``gutree simulate --policy gut-fc`` builds them (``trial_parts``).
- ``magent2``: MAgent2 ``battle`` driven through its GridWorld as ``bench_sim.py``'s
  ``magent2 raw`` does (``set_action`` per group, ``step``, ``get_reward``, ``clear_dead``;
  no observations), random actions drawn in advance.

Maps keep the density of the 25v25 cell: gutree uses ``ExploreConfig.for_teams(n, n)``
(the layout scaled by ``sqrt(n / 25)``), MAgent2 ``map_size = round(28 * sqrt(n / 25))``
(28 holds 25 a side in ``bench_sim.py``). MAgent2's ``generate_map`` derives its team size
from the map (``int(sqrt(0.04 * size**2))**2``, 121 for 100); so its two square blocks are
laid out here exactly as ``generate_map`` lays them (every other cell, 3 cells either side
of the centre line) with exactly ``n`` agents a side.

Measurement, the same at every size: each point (engine, size) runs in a fresh
subprocess, so its peak RSS is its own. There, after a warm-up (numba kernels loaded or
compiled, a 25v25 run of the same policies: compilation is excluded), ``--rounds``
rounds each time the window of ticks 5 to 5 + K of a fresh world (same seed), repeated
within a round until ``--seconds`` of timed work (one window at the large sizes); the
median round is kept. K is ``--ticks`` or, by default, a per-size value (:data:`TICKS`)
that keeps the large sizes within minutes. Then one whole trial (MAgent2: an episode to
``max_cycles`` 1000 or until a side is gone) within ``--trial-seconds``: its columns are
empty when it did not finish. Memory: ``peak_rss_mb`` is the subprocess's
``ru_maxrss`` (interpreter, libraries and compiled code included), ``rss_delta_mb`` its
growth after the warm-up (``base_rss_mb``), ``py_peak_mb`` the tracemalloc peak of a
separate untimed pass (build + the first ticks; it sees numpy buffers but not MAgent2's
C++ memory).

Columns of ``scale.csv``: see :data:`COLUMNS`. ``ns_per_agent_tick`` = wall time /
(ticks x agents of both sides at the start); ``speed_ratio`` = gutree world-steps/s /
MAgent2 world-steps/s at the same size (> 1: gutree faster). MAgent2 missing: the script
says so and measures gutree alone (ratios empty).
"""

from __future__ import annotations

import argparse
import csv
import datetime
import json
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
import tracemalloc
from collections.abc import Callable
from pathlib import Path
from typing import Any

from gutree.domain.explore.registry import REGISTRY

WORLDS = tuple(w.name for w in REGISTRY.worlds)
ENGINES = ("gutree-raw", "gutree-gut-fc", "magent2")
SIZES = (25, 100, 250, 1000, 5000)
TICKS = {25: 500, 100: 500, 250: 200, 1000: 50, 5000: 20}  # default K per size
START_TICK = 5
MAGENT_MAP_25 = 28
MAGENT_CYCLES = 1000
RESULTS = Path(__file__).resolve().parent / "results"
COLUMNS = (
    "engine", "agents_per_side", "agents_total", "map_width", "map_height", "ticks_window",
    "rounds", "world_steps_per_s", "ns_per_agent_tick", "speed_ratio", "trial_finished",
    "trial_ticks", "trial_seconds", "trial_steps_per_s", "build_seconds", "peak_rss_mb",
    "base_rss_mb", "rss_delta_mb", "py_peak_mb", "world", "date", "machine",
)  # fmt: skip
Stepper = Callable[[int], int]  # run up to k world steps, return the steps run


# ------------------------------------------------------------------ worlds (one point)
def _gutree_world(
    engine: str, n: int, seed: int, world: str
) -> tuple[Stepper, tuple[float, float]]:
    from gutree.domain.explore import (
        ExploreConfig,
        NearestExplorers,
        SelfInterestedAliens,
        Simulator,
    )
    from gutree.experiments.spec import TrialSpec
    from gutree.experiments.trial import trial_parts

    config = ExploreConfig.for_teams(n, n, world=world)
    if engine == "gutree-raw":
        sim = Simulator(config, NearestExplorers(), SelfInterestedAliens(), seed, trace_every=0)
    else:
        spec = TrialSpec("scale", 0, seed, n, n, "gut-fc", "self", "complete")
        _, explorers, aliens = trial_parts(spec)  # the policies; the world is ``world``'s
        sim = Simulator(config, explorers, aliens, seed, trace_every=0)
    return sim.step, (config.map_width, config.map_height)


def magent_map_size(n: int) -> int:
    """MAgent2's map side for ``n`` a side at the density of 28 for 25 a side (at least
    12, battle's minimum)."""
    return max(12, round(MAGENT_MAP_25 * math.sqrt(n / 25)))


def magent_positions(n: int, size: int) -> tuple[list[list[int]], list[list[int]]]:
    """``n`` positions a side in battle's ``generate_map`` pattern (two square blocks,
    every other cell, 3 cells either side of the centre line), exactly ``n`` each."""
    gap, side = 3, 2 * math.ceil(math.sqrt(n))
    y0 = (size - side) // 2

    def block(x0: int) -> list[list[int]]:
        pos = [[x, y, 0] for x in range(x0, x0 + side, 2) for y in range(y0, y0 + side, 2)
               if 0 < x < size - 1 and 0 < y < size - 1]  # fmt: skip
        if len(pos) < n:
            raise ValueError(f"map_size {size} holds {len(pos)} of {n} agents a side")
        return pos[:n]

    return block(size // 2 - gap - side), block(size // 2 + gap)


def _magent_world(n: int, seed: int) -> tuple[Stepper, tuple[float, float]]:
    import numpy as np
    from magent2.environments import battle_v4

    size = magent_map_size(n)
    penv = battle_v4.parallel_env(map_size=size, max_cycles=MAGENT_CYCLES)
    penv.reset(seed=seed)
    gw = penv.unwrapped.env
    handles = gw.get_handles()
    gw.reset()
    for handle, pos in zip(handles, magent_positions(n, size), strict=True):
        gw.add_agents(handle, method="custom", pos=pos)
    if [gw.get_num(h) for h in handles] != [n, n]:
        raise RuntimeError(f"MAgent2 placed {[gw.get_num(h) for h in handles]}, not {n} a side")
    n_act = min(int(gw.get_action_space(h)[0]) for h in handles)
    table = np.random.default_rng(seed).integers(0, n_act, size=(64, n), dtype=np.int32)
    count = [0]

    def step(k: int) -> int:
        for i in range(k):
            row = table[(count[0] + i) & 63]
            for h in handles:
                gw.set_action(h, row[: gw.get_num(h)])
            done = gw.step()
            for h in handles:
                gw.get_reward(h)
            gw.clear_dead()
            if done or min(gw.get_num(h) for h in handles) == 0:
                count[0] += i + 1
                return i + 1
        count[0] += k
        return k

    return step, (float(size), float(size))


def make_world(
    engine: str, n: int, seed: int, world: str = REGISTRY.default_world
) -> tuple[Stepper, tuple[float, float]]:
    """A fresh world of ``engine`` with ``n`` a side: its stepper and map size."""
    if engine == "magent2":
        return _magent_world(n, seed)
    return _gutree_world(engine, n, seed, world)


# --------------------------------------------------------------------- measuring
def _warm_up(engine: str, seed: int, world: str) -> None:
    """Compilation and first-call costs, outside every timing."""
    if engine != "magent2":
        from gutree.warmup import warm_up

        warm_up()
    make_world(engine, 25, seed, world)[0](300)


def _round(
    engine: str, n: int, seed: int, ticks: int, seconds: float, world: str
) -> tuple[int, float]:
    """One round: windows of ``ticks`` from tick 5 of fresh worlds until ``seconds``."""
    ran, timed = 0, 0.0
    while timed < seconds or ran == 0:
        step = make_world(engine, n, seed, world)[0]
        if step(START_TICK) < START_TICK:
            raise RuntimeError(f"{engine} {n}v{n}: the world ended before tick {START_TICK}")
        t0 = time.perf_counter()
        ran += step(ticks)
        timed += time.perf_counter() - t0
    return ran, timed


def _trial(
    engine: str, n: int, seed: int, budget: float, per_tick: float, world: str
) -> dict[str, Any]:
    """One whole trial (MAgent2: one episode) within ``budget`` seconds."""
    cap = MAGENT_CYCLES if engine == "magent2" else sys.maxsize
    chunk = max(1, min(10_000, int(0.2 / max(per_tick, 1e-9))))
    step = make_world(engine, n, seed, world)[0]
    ticks, finished, t0 = 0, False, time.perf_counter()
    while time.perf_counter() - t0 < budget:
        want = min(chunk, cap - ticks)
        got = step(want)
        ticks += got
        if got < want or ticks >= cap:
            finished = True
            break
    elapsed = time.perf_counter() - t0
    if not finished:
        return {"trial_finished": False, "trial_ticks": ticks, "trial_seconds": elapsed}
    return {"trial_finished": True, "trial_ticks": ticks, "trial_seconds": elapsed,
            "trial_steps_per_s": ticks / elapsed}  # fmt: skip


def _rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux


def measure_point(engine: str, n: int, args: argparse.Namespace) -> dict[str, Any]:
    """Every column of one (engine, size) point, measured in this process."""
    ticks = args.ticks or TICKS.get(n, max(20, min(500, 25_000 // n)))
    _warm_up(engine, args.seed, args.world)
    base = _rss_mb()
    t0 = time.perf_counter()
    _, (width, height) = make_world(engine, n, args.seed, args.world)
    build = time.perf_counter() - t0
    rounds = [_round(engine, n, args.seed, ticks, args.seconds, args.world)
              for _ in range(args.rounds)]  # fmt: skip
    per_tick = statistics.median(t / r for r, t in rounds)
    row: dict[str, Any] = {
        "engine": engine, "agents_per_side": n, "agents_total": 2 * n,
        "map_width": width, "map_height": height, "ticks_window": ticks,
        "rounds": args.rounds, "world_steps_per_s": 1.0 / per_tick,
        "ns_per_agent_tick": per_tick / (2 * n) * 1e9, "build_seconds": build,
    }  # fmt: skip
    if args.trial_seconds > 0:
        row.update(_trial(engine, n, args.seed, args.trial_seconds, per_tick, args.world))
    tracemalloc.start()
    make_world(engine, n, args.seed, args.world)[0](START_TICK + min(ticks, 20))
    row["py_peak_mb"] = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    peak = _rss_mb()
    row.update(peak_rss_mb=peak, base_rss_mb=base, rss_delta_mb=peak - base)
    return row


# ---------------------------------------------------------------- orchestration
def magent_available() -> str | None:
    """None if MAgent2's battle env imports, else why not (one line)."""
    try:
        from magent2.environments import battle_v4  # noqa: F401
    except Exception as exc:  # an absent or broken install: measure gutree alone
        return f"{type(exc).__name__}: {exc}"
    return None


def run_point(engine: str, n: int, args: argparse.Namespace) -> dict[str, Any]:
    """One point in a fresh subprocess (a clean peak RSS); its JSON row."""
    cmd = [sys.executable, __file__, "--point", engine, str(n), "--rounds", str(args.rounds),
           "--seconds", str(args.seconds), "--trial-seconds", str(args.trial_seconds),
           "--seed", str(args.seed), "--ticks", str(args.ticks), "--world", args.world]  # fmt: skip
    done = subprocess.run(cmd, capture_output=True, text=True, check=False, env=os.environ)
    lines = [x for x in done.stdout.splitlines() if x.startswith("RESULT ")]
    if done.returncode != 0 or not lines:
        raise RuntimeError(f"{engine} {n}v{n} failed (exit {done.returncode}):\n{done.stderr}")
    row: dict[str, Any] = json.loads(lines[-1][len("RESULT ") :])
    return row


def add_ratios(rows: list[dict[str, Any]]) -> None:
    """``speed_ratio`` of each gutree row against MAgent2 at the same size."""
    magent = {r["agents_per_side"]: r for r in rows if r["engine"] == "magent2"}
    for r in rows:
        ref = magent.get(r["agents_per_side"])
        if r["engine"] != "magent2" and ref is not None:
            r["speed_ratio"] = r["world_steps_per_s"] / ref["world_steps_per_s"]


def machine() -> str:
    return f"{platform.platform()}, {platform.machine()}, {os.cpu_count()} CPUs"


def _cell(value: Any) -> str:
    """A CSV cell: empty for a missing value, 6 significant digits for a float."""
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def _show(value: Any) -> str:
    """A table cell: thousands separators from 100 on, 3 significant digits below."""
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:,.0f}" if abs(value) >= 100 else f"{value:.3g}"
    return str(value)


def write_csv(rows: list[dict[str, Any]], path: Path) -> None:
    with path.open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        for r in rows:
            writer.writerow({c: _cell(r.get(c)) for c in COLUMNS})


def print_table(rows: list[dict[str, Any]]) -> None:
    head = ("engine", "n/side", "K", "steps/s", "ns/agent-tick", "ratio", "trial steps/s",
            "peak RSS MB", "py peak MB")  # fmt: skip
    keys = ("engine", "agents_per_side", "ticks_window", "world_steps_per_s",
            "ns_per_agent_tick", "speed_ratio", "trial_steps_per_s", "peak_rss_mb",
            "py_peak_mb")  # fmt: skip
    cells = [list(head)] + [[_show(r.get(k)) for k in keys] for r in rows]
    widths = [max(len(c[i]) for c in cells) for i in range(len(head))]
    for line in cells:
        print("  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in
                        enumerate(zip(line, widths, strict=True))))  # fmt: skip


def plot(rows: list[dict[str, Any]], path: Path, caption: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    labels = {"gutree-raw": "gutree raw", "gutree-gut-fc": "gutree gut-fc",
              "magent2": "MAgent2 battle"}  # fmt: skip
    for engine in ENGINES:
        pts = sorted((r["agents_per_side"], r["ns_per_agent_tick"]) for r in rows
                     if r["engine"] == engine)  # fmt: skip
        if pts:
            ax.plot(*zip(*pts, strict=True), marker="o", label=labels[engine])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("agents per side")
    ax.set_ylabel("ns per agent-tick (wall / (ticks x agents))")
    ax.set_title(f"Swarm scale, same density as 25v25\n{caption}", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=(__doc__ or "").split("\n")[0])
    ap.add_argument("--sizes", help=f"agents a side, comma-separated (default {SIZES})")
    ap.add_argument("--ticks", type=int, default=0, help="K (ticks 5..5+K); 0: per size")
    ap.add_argument("--rounds", type=int, default=3, help="rounds a point (median kept)")
    ap.add_argument("--seconds", type=float, default=1.0, help="timed seconds a round (min)")
    ap.add_argument("--trial-seconds", type=float, default=10.0, help="whole-trial budget")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--world", choices=WORLDS, default=REGISTRY.default_world,
                    help="gutree's world (default: the default world; explore_v0: no bodies, "
                    "the first world)")  # fmt: skip
    ap.add_argument("--quick", action="store_true", help="smoke test: 25,100, few ticks")
    ap.add_argument("--out", type=Path, default=RESULTS, help="where scale.csv/png go")
    ap.add_argument("--point", nargs=2, metavar=("ENGINE", "N"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.quick:
        args.sizes, args.ticks, args.rounds = args.sizes or "25,100", args.ticks or 20, 1
        args.seconds, args.trial_seconds = 0.05, min(args.trial_seconds, 2.0)
    try:
        args.size_list = [int(s) for s in (args.sizes or ",".join(map(str, SIZES))).split(",")]
    except ValueError:
        ap.error(f"--sizes: must be comma-separated integers in [1, 5000], got {args.sizes!r}")
    if not all(1 <= s <= 5000 for s in args.size_list) or args.ticks < 0 or args.rounds < 1:
        ap.error("--sizes in [1, 5000], --ticks >= 0 and --rounds >= 1")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    if args.point:
        print("RESULT " + json.dumps(measure_point(args.point[0], int(args.point[1]), args)))
        return 0
    missing = magent_available()
    engines = ENGINES if missing is None else ENGINES[:2]
    if missing is not None:
        print(f"MAgent2 is not available ({missing}): measuring gutree only")
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
    caption = f"{stamp}; {machine()}; gutree world {args.world}"
    print(f"bench_scale {caption}\nsizes {args.size_list}; a subprocess per point\n")
    rows = []
    for n in args.size_list:
        for engine in engines:
            row = run_point(engine, n, args)
            world = args.world if engine != "magent2" else ""
            row.update(date=stamp, machine=machine(), world=world)
            rows.append(row)
            print(f"  {engine} {n}v{n}: {row['world_steps_per_s']:,.1f} world-steps/s", flush=True)
    add_ratios(rows)
    print()
    print_table(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    write_csv(rows, args.out / "scale.csv")
    plot(rows, args.out / "scale.png", caption)
    print(f"\nwritten: {args.out / 'scale.csv'}, {args.out / 'scale.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""World-steps per second: the Explore simulator and its PettingZoo env vs MAgent2 battle_v4.

Run: ``.venv/bin/python benchmarks/bench_sim.py [--seconds 1.5] [--rounds 3] [--check]``

All four engines are measured in one run, 25 vs 25, interleaved in ``--rounds`` rounds of
``--seconds`` each (the median round is reported, so background load hits every engine
alike); JIT compilation and first resets are warmed up before timing.

- ``gutree raw``: :meth:`Simulator.run` with the default policies (NearestExplorers vs
  SelfInterestedAliens), trials back to back; world steps = simulator ticks.
- ``gutree env``: ``explore_v0`` ParallelEnv, 25 learnable explorers, random actions,
  ``ticks_per_step=1`` (one env step = one world step, as in MAgent2); reset when done.
  Also reported (not part of the acceptance): the default ``ticks_per_step=8`` and both
  sides learnable.
- ``magent2 raw``: ``battle_v4.parallel_env(map_size=28)`` (25 vs 25; printed) driven
  through its GridWorld (``env.unwrapped.env``) the way ``magent_parallel_env.step``
  does: ``set_action`` per group, ``step()``, ``get_reward`` per group, ``clear_dead()``;
  reset (``reset`` + ``generate_map``) when a side is gone or after 1000 steps. A variant
  that also reads ``get_observation`` per group is printed for information.
- ``magent2 env``: its PettingZoo ParallelEnv with random actions (max_cycles 1000).

Random actions are drawn in advance from one seeded Generator per engine, so sampling
costs the same for every env. Acceptance (issue 4, point 2): gutree raw >= 1.0x magent2
raw and gutree env >= 1.0x magent2 env; ``--check`` exits 1 if either fails.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable

import numpy as np

from gutree.domain.explore import ExploreConfig, NearestExplorers, SelfInterestedAliens, Simulator
from gutree.domain.explore.config import WORLDS
from gutree.domain.explore.env.parallel import parallel_env
from gutree.domain.explore.registry import REGISTRY

#: The world measured unless ``--world`` names another.
DEFAULT = REGISTRY.default_world

Runner = Callable[[float], tuple[int, float]]  # seconds -> (world steps, elapsed)
N_SIDE = 25
MAGENT_MAP = 28


def world_config(world: str) -> ExploreConfig:
    """The 25v25 config of the declared world ``world``."""
    return ExploreConfig.from_world(world, n_explorers=N_SIDE, n_aliens=N_SIDE)


def gutree_raw(seed: int, world: str = DEFAULT) -> Runner:
    config = world_config(world)
    trial = [seed]

    def run(seconds: float) -> tuple[int, float]:
        steps, t0 = 0, time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            sim = Simulator(config, NearestExplorers(), SelfInterestedAliens(), trial[0])
            trial[0] += 1
            steps += sim.run().steps
        return steps, time.perf_counter() - t0

    Simulator(config, NearestExplorers(), SelfInterestedAliens(), 0).step(3000)  # JIT warm-up
    return run


def _pz_runner(env, seed: int, ticks: int) -> Runner:  # type: ignore[no-untyped-def]
    """Random actions on a PettingZoo ParallelEnv; world steps = env steps x ticks."""
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    n_actions = {a: int(env.action_space(a).n) for a in env.possible_agents}
    table = {a: rng.integers(n, size=4096).tolist() for a, n in n_actions.items()}
    k = [0]

    def run(seconds: float) -> tuple[int, float]:
        steps, t0 = 0, time.perf_counter()
        i = k[0]
        while time.perf_counter() - t0 < seconds:
            for _ in range(100):
                j = i & 4095
                env.step({a: table[a][j] for a in env.agents})
                i += 1
                steps += 1
                if not env.agents:
                    env.reset()
        k[0] = i
        return steps * ticks, time.perf_counter() - t0

    run(0.2)  # warm-up (JIT, first reset)
    return run


def gutree_env(
    seed: int, ticks: int = 1, learnable: str = "explorers", world: str = DEFAULT
) -> Runner:
    config = world_config(world)
    return _pz_runner(parallel_env(config=config, ticks_per_step=ticks, learnable=learnable),
                      seed, ticks)  # fmt: skip


def magent_env(seed: int) -> Runner:
    from magent2.environments import battle_v4

    return _pz_runner(battle_v4.parallel_env(map_size=MAGENT_MAP, max_cycles=1000), seed, 1)


def magent_raw(seed: int, observe: bool = False) -> Runner:
    from magent2.environments import battle_v4

    penv = battle_v4.parallel_env(map_size=MAGENT_MAP, max_cycles=1000)
    penv.reset(seed=seed)
    base = penv.unwrapped
    gw = base.env
    handles = gw.get_handles()
    n_act = [int(gw.get_action_space(h)[0]) for h in handles]
    rng = np.random.default_rng(seed)
    table = rng.integers(0, min(n_act), size=(4096, 64), dtype=np.int32)

    def restart() -> None:
        gw.reset()
        base.generate_map()

    def run(seconds: float) -> tuple[int, float]:
        steps, ep, t0 = 0, 0, time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            for _ in range(100):
                row = table[steps & 4095]
                for h in handles:
                    n = gw.get_num(h)
                    gw.set_action(h, row[:n])
                    if observe:
                        gw.get_observation(h)
                done = gw.step()
                for h in handles:
                    gw.get_reward(h)
                gw.clear_dead()
                steps += 1
                ep += 1
                if done or ep >= 1000 or min(gw.get_num(h) for h in handles) == 0:
                    restart()
                    ep = 0
        return steps, time.perf_counter() - t0

    restart()
    run(0.2)
    return run


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=1.5, help="seconds a round per engine")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (median kept)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--check", action="store_true", help="exit 1 if an acceptance ratio < 1")
    ap.add_argument(
        "--world",
        choices=WORLDS,
        default=DEFAULT,
        help="the gutree world (default: the default world; explore_v0: the figures of "
        "earlier releases)",
    )
    args = ap.parse_args(argv)
    w = args.world

    from magent2.environments import battle_v4

    probe = battle_v4.parallel_env(map_size=MAGENT_MAP)
    probe.reset(seed=args.seed)
    sizes = [probe.unwrapped.env.get_num(h) for h in probe.unwrapped.env.get_handles()]
    print(f"MAgent2 battle_v4 map_size={MAGENT_MAP}: {sizes[0]} vs {sizes[1]} agents")
    print(f"gutree {w}: {N_SIDE} vs {N_SIDE}; {args.rounds} rounds x {args.seconds}s\n")

    engines: dict[str, Runner] = {
        "gutree raw (default policies)": gutree_raw(args.seed, w),
        "magent2 raw (GridWorld)": magent_raw(args.seed),
        f"gutree env ({w}, 1 tick/step)": gutree_env(args.seed, world=w),
        "magent2 env (battle_v4 ParallelEnv)": magent_env(args.seed),
        "magent2 raw + get_observation [info]": magent_raw(args.seed, observe=True),
        "gutree env, 8 ticks/step [info]": gutree_env(args.seed, ticks=8, world=w),
        "gutree env, both sides, 1 tick/step [info]": gutree_env(
            args.seed, learnable="both", world=w
        ),
    }
    rates: dict[str, list[float]] = {name: [] for name in engines}
    for _ in range(args.rounds):
        for name, run in engines.items():
            steps, elapsed = run(args.seconds)
            rates[name].append(steps / elapsed)
    med = {name: statistics.median(r) for name, r in rates.items()}
    width = max(map(len, med))
    print(f"{'engine':<{width}}  world-steps/s (median; rounds)")
    for name, value in med.items():
        rounds = ", ".join(f"{r:,.0f}" for r in rates[name])
        print(f"{name:<{width}}  {value:>12,.0f}   ({rounds})")
    raw_ratio = med["gutree raw (default policies)"] / med["magent2 raw (GridWorld)"]
    env_ratio = med[f"gutree env ({w}, 1 tick/step)"] / med["magent2 env (battle_v4 ParallelEnv)"]
    print(f"\nratio raw: gutree / magent2 = {raw_ratio:.2f}x  (target >= 1.0)")
    print(f"ratio env: gutree / magent2 = {env_ratio:.2f}x  (target >= 1.0)")
    ok = raw_ratio >= 1.0 and env_ratio >= 1.0
    print("acceptance:", "PASS" if ok else "FAIL")
    return 0 if ok or not args.check else 1


if __name__ == "__main__":
    sys.exit(main())

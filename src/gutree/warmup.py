"""Compile gutree's numba kernels once and cache them (``python -m gutree.warmup``).

The kernels are compiled with ``cache=True`` (:mod:`gutree._jit`): the first process that
calls one compiles it (about 100 s of CPU in all) and writes it to the package's
``__pycache__``; later processes load it in milliseconds. ``make run`` and ``make test``
call this right after installing, so that no experiment worker compiles at run time.

What it does, and says as it goes:

1. If the cache already holds the kernels (:func:`cached`), nothing is compiled; step 3
   loads them (a few seconds).
2. Otherwise the kernels are compiled in two independent groups (:data:`CHAINS`), in
   parallel processes when the machine has two cores or more: the tick loop (the
   simulator's rules), and the game solvers followed by the views and every policy's
   decision kernels. Each process writes what it compiled to the cache, where the
   others (and every later run) load it. The groups share no kernel that would be
   compiled for two different signatures at once, so two processes never write two
   entries of one kernel's cache index at the same time.
3. :func:`warm_up` then plays, in this process, one small trial of every code path
   ``make run`` takes (each explorer policy of the paper's cells, each information
   model, the QMIX-style aliens, mountains): it loads the kernels of step 2 and compiles
   whatever a group missed, so no worker of the run compiles.

Its results are discarded; it never changes a trial (the kernels are the same code
whether compiled here or at first use).
"""

from __future__ import annotations

import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from gutree.domain.explore import ExploreConfig, Simulator, run_trial
from gutree.games import solve, solve_batch
from gutree.policies import make_alien_policy, make_explorer_policy

#: Every explorer policy and information model of ``gutree reproduce``'s cells
#: (experiments/grids.py): the baselines, the paper's policies, GUT (FC)'s information
#: models.
EXPLORERS: tuple[tuple[str, str], ...] = (
    ("nearest", "complete"),
    ("rush", "complete"),
    ("gut-nc", "complete"),
    ("qmix-greedy", "complete"),
    ("gut-pc", "complete"),
    ("gut-fc", "complete"),
    ("gut-fc", "linear"),
    ("gut-fc", "poly"),
    ("gut-fc", "learned"),
)
ALIENS: tuple[str, ...] = ("self", "qmix-greedy")


def _games() -> None:
    """The zero-sum solvers (one game and batches, each shape the GUT levels use)."""
    rng = np.random.default_rng(np.random.SeedSequence(0))
    for shape in ((2, 2), (3, 3), (3, 2)):
        solve_batch(rng.normal(size=(4, *shape)))
        solve(rng.normal(size=shape))


def _views() -> None:
    """The start layout and the two sides' views (perception's range queries, graphs)."""
    for mountains in (0, 2):
        config = ExploreConfig.from_dict({"n_mountains": mountains})
        sim = Simulator(config, None, None, np.random.SeedSequence(mountains), trace_every=0)
        sim.explorer_view()
        sim.alien_view()


def _tick_loop() -> None:
    """The compiled tick loop (every rule of a tick) and the orders' bookkeeping, driven
    without any policy: the trial stops at each decision and is given fixed orders."""
    from gutree.domain.explore.contract import AlienOrders, ExplorerOrders

    for mountains in (0, 2):
        config = ExploreConfig.from_dict({"n_mountains": mountains})
        sim = Simulator(config, None, None, np.random.SeedSequence(mountains), trace_every=0)
        n_e, n_a = config.n_explorers, config.n_aliens
        none = np.full(n_a, -1, dtype=np.int64)
        for _ in range(3):
            sim.step(200)
            if sim.needs_explorer_decision:
                sim.apply_explorer_orders(ExplorerOrders.patrol(n_e))
            if sim.needs_alien_decision:
                sim.apply_alien_orders(AlienOrders(none, np.zeros(n_a, dtype=np.int64)))


def _decisions() -> None:
    """Every policy's decision kernels, on a start layout whose aliens all stand within
    sight of the explorers (so that every policy decides), without running the tick loop
    (the other group compiles it)."""
    for mountains in (0, 2):
        config = ExploreConfig.from_dict({"n_mountains": mountains})
        rng = np.random.default_rng(np.random.SeedSequence(mountains))
        sim = Simulator(config, None, None, rng, trace_every=0)
        s, n_e = sim.state, config.n_explorers
        near = np.array([0.5 * config.explorer_sensing_range, 0.0])
        s.pos[n_e:] = s.pos[:n_e][: config.n_aliens] + near
        s.known[:] = True
        s.new_pending[:] = True
        for name, info in EXPLORERS:
            policy = make_explorer_policy(name, info=info)
            policy.reset(config, rng)
            sim.apply_explorer_orders(policy.decide(sim.explorer_view(), rng))
        for alien in ALIENS:
            alien_policy = make_alien_policy(alien)
            alien_policy.reset(config, rng)
            sim.apply_alien_orders(alien_policy.decide(sim.alien_view(), rng))


#: The groups of kernels compiled in parallel: each chain runs in its own process, its
#: steps in order. The decisions call the game solvers and the views, so they come after
#: the solvers in their chain and after the views in the other (done by then, and
#: loaded from the cache: the views take a few seconds, the solvers about 25).
CHAINS: dict[str, tuple[tuple[str, Callable[[], None]], ...]] = {
    "simulator": (
        ("the start layout and the views", _views),
        ("the tick loop (sense, move, bodies, fight)", _tick_loop),
    ),
    "decisions": (
        ("the game solvers", _games),
        ("the policies' decisions", _decisions),
    ),
}
#: CPU seconds each chain took to compile on the reference 2-core machine (2026-12-21),
#: for the estimate printed before compiling.
CHAIN_SECONDS: dict[str, float] = {"simulator": 52.0, "decisions": 55.0}


def warm_up() -> float:
    """Compile (or load) every kernel a trial of ``make run`` uses, in this process: one
    25v25 trial of each explorer policy and information model of the paper's cells, the
    QMIX-style aliens with mountains. Returns the seconds it took."""
    start = time.perf_counter()
    _games()
    for name, info in EXPLORERS:
        for mountains, aliens in ((0, "self"), (2, "qmix-greedy")):
            if mountains and name != "gut-fc":
                continue  # the paper's mountain cells play GUT (FC) only
            config = ExploreConfig.from_dict({"n_mountains": mountains})
            run_trial(
                config,
                make_explorer_policy(name, info=info),
                make_alien_policy(aliens),
                np.random.SeedSequence(mountains),
            )
    return time.perf_counter() - start


def cached() -> bool:
    """Whether the cache holds entries of the kernels every group compiles (the tick
    loop, the solvers, the GUT's features), for today's sources (:mod:`gutree._jit`)."""
    from gutree.domain.explore.gut.features_kernel import features_kernel
    from gutree.domain.explore.sim.loop import run_ticks
    from gutree.games.small import solve_small_batch

    return all(_has_entries(d) for d in (run_ticks, solve_small_batch, features_kernel))


def _has_entries(dispatcher: Any) -> bool:
    try:  # numba's cache index (a stale index reads as empty)
        return bool(dispatcher._cache._cache_file._load_index())
    except Exception:  # another numba layout: say "not cached" and compile (or load)
        return False


def run_chain(name: str) -> None:
    """Compile one group (:data:`CHAINS`), printing each step's time."""
    for label, step in CHAINS[name]:
        t0 = time.perf_counter()
        step()
        print(f"  {label}: {time.perf_counter() - t0:.1f} s", flush=True)


def compile_all(processes: int) -> float:
    """Compile every group, ``processes`` at a time (one: in this process, in turn), then
    :func:`warm_up`; print what it does; return the seconds it took."""
    start = time.perf_counter()
    if cached():
        print("gutree: the simulator's kernels were compiled before; loading them from the "
              "cache", flush=True)  # fmt: skip
    else:
        parallel = processes > 1
        chains = list(CHAINS)
        estimate = max(CHAIN_SECONDS.values()) if parallel else sum(CHAIN_SECONDS.values())
        how = f"{len(chains)} groups in parallel" if parallel else "one group after the other"
        print(f"gutree: compiling the simulator's kernels, once: ~{estimate:.0f} s ({how}; "
              "later runs load them in seconds)", flush=True)  # fmt: skip
        if parallel:
            _run_parallel(chains)
        else:
            for name in chains:
                run_chain(name)
    t0 = time.perf_counter()
    warm_up()
    print(f"  every trial path of make run, loaded from the cache: "
          f"{time.perf_counter() - t0:.1f} s", flush=True)  # fmt: skip
    return time.perf_counter() - start


def _run_parallel(chains: list[str]) -> None:
    """One process a chain (``python -m gutree.warmup --chain NAME``); raise if one fails."""
    procs = [subprocess.Popen([sys.executable, "-m", "gutree.warmup", "--chain", name])
             for name in chains]  # fmt: skip
    failed = [name for name, proc in zip(chains, procs, strict=True) if proc.wait() != 0]
    if failed:
        raise RuntimeError(f"gutree.warmup: compiling {', '.join(failed)} failed (see above)")


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m gutree.warmup`` (``--chain NAME``: one group only)."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) == 2 and args[0] == "--chain" and args[1] in CHAINS:
        run_chain(args[1])
        return 0
    if args:
        print(f"error: usage: python -m gutree.warmup [--chain {{{','.join(CHAINS)}}}], "
              f"got {' '.join(args)!r}", file=sys.stderr)  # fmt: skip
        return 2
    from gutree.experiments.backends import available_cores

    seconds = compile_all(min(len(CHAINS), available_cores()))
    print(f"gutree: numba kernels ready (compiled and cached) in {seconds:.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

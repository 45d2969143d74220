"""Compile gutree's numba kernels once and cache them (``python -m gutree.warmup``).

The kernels are compiled with ``cache=True``: the first process that calls one compiles it
(tens of seconds in all) and writes it to the package's ``__pycache__``; later processes
load it in milliseconds. ``make run`` and ``make test`` call this right after installing,
so that the first experiment run does not pay the compilation in every worker at once.
It plays one small trial of each code path (the simulator with mountains, a GUT decision,
the QMIX-style aliens, an information model) and a batch of games; its results are
discarded.
"""

from __future__ import annotations

import time

import numpy as np

from gutree.domain.explore import ExploreConfig, run_trial
from gutree.games import solve, solve_batch
from gutree.policies import make_alien_policy, make_explorer_policy


def warm_up() -> float:
    """Compile (or load) every kernel a trial uses; return the seconds it took."""
    start = time.perf_counter()
    rng = np.random.default_rng(np.random.SeedSequence(0))
    for shape in ((2, 2), (3, 3), (3, 2)):
        solve_batch(rng.normal(size=(4, *shape)))
        solve(rng.normal(size=shape))
    for mountains, aliens in ((0, "self"), (2, "qmix-greedy")):
        config = ExploreConfig.from_dict({"n_mountains": mountains})
        result = run_trial(
            config,
            make_explorer_policy("gut-fc", info="linear"),
            make_alien_policy(aliens),
            np.random.SeedSequence(mountains),
        )
        if result.decisions == 0:  # pragma: no cover - a layout without any contact
            raise RuntimeError("gutree.warmup: the warm-up trial took no decision")
    return time.perf_counter() - start


def main() -> None:
    """Entry point of ``python -m gutree.warmup``."""
    print(f"gutree: numba kernels compiled and cached in {warm_up():.1f} s")


if __name__ == "__main__":
    main()

"""Benchmark of the zero-sum engine against pygambit, nashpy and scipy, in one run.

Usage::

    .venv/bin/python benchmarks/bench_games.py            # full run (a few minutes)
    .venv/bin/python benchmarks/bench_games.py --quick    # short run

Prints, per size, the median microseconds per game of each solver and its ratio to
gutree's single-game ``solve``; the batched ``solve_batch`` per game; the nashpy
``support_enumeration`` failures (games where none of its equilibria has the game's
value); and the acceptance figures of issue 2.
"""

from __future__ import annotations

import argparse
import functools
import time
import warnings
from collections.abc import Callable
from fractions import Fraction

import nashpy
import numpy as np
import pygambit
from scipy.optimize import linprog

from gutree.games import solve, solve_batch
from gutree.games.lp import maxmin_lp

print = functools.partial(print, flush=True)  # progress visible when piped

SIZES = [(2, 2), (2, 3), (3, 3), (10, 10), (50, 50)]
# Combinations skipped as absurdly slow (exponential in the size):
SKIP = {
    ("nashpy support_enumeration", (10, 10)): "exponential: 184,755 support pairs",
    ("nashpy support_enumeration", (50, 50)): "exponential",
    ("pygambit enummixed_solve", (50, 50)): "vertex enumeration of a 50-d polytope",
    ("nashpy lemke_howson", (10, 10)): "nashpy 0.0.41 pivoting overflows and does not end",
    ("nashpy lemke_howson", (50, 50)): "as at 10x10",
    ("pygambit lp_solve(rational)", (50, 50)): "exact rationals of float entries: ~40 s a game",
}


def _gambit_game(a: np.ndarray, rational: bool) -> object:
    m = np.array([[Fraction(float(v)) for v in row] for row in a], dtype=object) if rational else a
    return pygambit.StrategicGame.from_arrays(m, -m)


def _linprog(a: np.ndarray) -> float:
    # the raw peer: scipy's HiGHS on the same LP formulation, without gutree's polishing
    res = linprog(**maxmin_lp(a), method="highs")
    assert res.status == 0
    return float(res.x[-1])


def solvers() -> dict[str, Callable[[np.ndarray], object]]:
    return {
        "gutree solve": lambda a: solve(a),
        "pygambit lp_solve(float)": lambda a: pygambit.nash.lp_solve(
            _gambit_game(a, False), rational=False
        ),
        "pygambit lp_solve(rational)": lambda a: pygambit.nash.lp_solve(
            _gambit_game(a, True), rational=True
        ),
        "pygambit enummixed_solve": lambda a: pygambit.nash.enummixed_solve(
            _gambit_game(a, False), rational=False
        ),
        "nashpy linear_program": lambda a: nashpy.Game(a).linear_program(),
        "nashpy support_enumeration": lambda a: list(nashpy.Game(a).support_enumeration()),
        "nashpy lemke_howson": lambda a: nashpy.Game(a).lemke_howson(initial_dropped_label=0),
        "scipy linprog(highs)": _linprog,
    }


def time_per_game(f: Callable[[np.ndarray], object], games: np.ndarray, budget: float) -> float:
    """Median over games of the microseconds per call (calls repeated for fast solvers)."""
    t0 = time.perf_counter()
    f(games[0])
    one = time.perf_counter() - t0
    if one < 0.05:  # warm caches of fast solvers again, then time
        t0 = time.perf_counter()
        f(games[0])
        one = time.perf_counter() - t0
    reps = max(1, min(200, int(2e-3 / max(one, 1e-9))))
    out = []
    start = time.perf_counter()
    for a in games:
        t = time.perf_counter()
        for _ in range(reps):
            f(a)
        out.append((time.perf_counter() - t) / reps * 1e6)
        if time.perf_counter() - start > budget and len(out) >= 3:
            break
    return float(np.median(out))


def batch_per_game(p: np.ndarray, repeats: int) -> float:
    solve_batch(p[:2])
    best = []
    for _ in range(repeats):
        t = time.perf_counter()
        solve_batch(p)
        best.append((time.perf_counter() - t) / p.shape[0] * 1e6)
    return float(np.median(best))


def support_enumeration_failures(games: np.ndarray) -> int:
    fails = 0
    for a in games:
        v = solve(a).value
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            eqs = list(nashpy.Game(a).support_enumeration())
        if not any(abs(float(x @ a @ y) - v) <= 1e-9 * max(1, np.abs(a).max()) for x, y in eqs):
            fails += 1
    return fails


def mixed_games(rng: np.random.Generator, shape: tuple[int, int], n: int) -> np.ndarray:
    """Random games without a saddle point (the harder case)."""
    out = []
    while len(out) < n:
        a = rng.uniform(-1, 1, shape)
        if a.max(axis=0).min() - a.min(axis=1).max() > 1e-6:
            out.append(a)
    return np.array(out)


def main() -> None:
    warnings.simplefilter("ignore", RuntimeWarning)  # nashpy's tableau overflows
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="fewer games, shorter budgets")
    args = ap.parse_args()
    n_games = 30 if args.quick else 200
    budget = 0.3 if args.quick else 3.0
    rng = np.random.default_rng(np.random.SeedSequence(2026))
    table: dict[tuple[str, tuple[int, int]], float] = {}
    print(f"{'size':>6} {'solver':<30} {'median us/game':>15} {'x gutree':>10}  note")
    for shape in SIZES:
        games = rng.uniform(-1, 1, (n_games, *shape))
        base = time_per_game(solvers()["gutree solve"], games, budget)
        for name, f in solvers().items():
            label = f"{shape[0]}x{shape[1]}"
            if (name, shape) in SKIP:
                print(f"{label:>6} {name:<30} {'skipped':>15} {'':>10}  {SKIP[(name, shape)]}")
                continue
            us = base if name == "gutree solve" else time_per_game(f, games, budget)
            table[(name, shape)] = us
            print(f"{label:>6} {name:<30} {us:>15.1f} {us / base:>10.1f}")
        bp = rng.uniform(-1, 1, (10000 if shape[0] <= 3 else 200, *shape))
        bus = batch_per_game(bp, 5 if shape[0] <= 10 else 1)
        table[("gutree solve_batch", shape)] = bus
        note = f"N={bp.shape[0]} per call"
        print(f"{label:>6} {'gutree solve_batch':<30} {bus:>15.3f} {bus / base:>10.3f}  {note}")
    print()
    for shape in [(2, 3), (3, 3)]:
        g = rng.uniform(-1, 1, (300 if args.quick else 1000, *shape))
        fails = support_enumeration_failures(g)
        print(
            f"nashpy support_enumeration on random {shape[0]}x{shape[1]}: missed the "
            f"equilibrium in {fails}/{len(g)} games ({100 * fails / len(g):.1f}%)"
        )
    print()
    m2 = mixed_games(rng, (2, 2), n_games)
    m3 = mixed_games(rng, (3, 3), n_games)
    s2 = time_per_game(solvers()["gutree solve"], m2, budget)
    s3 = time_per_game(solvers()["gutree solve"], m3, budget)
    g3 = table[("pygambit lp_solve(float)", (3, 3))]
    s3r = table[("gutree solve", (3, 3))]
    b3 = table[("gutree solve_batch", (3, 3))]
    p25 = rng.uniform(-1, 1, (25, 3, 3))
    small = batch_per_game(p25, 200) * 25
    print("acceptance (issue 2):")
    print(
        f"  single 3x3 solve: {s3r:.1f} us random, {s3:.1f} us without saddle point; "
        f"pygambit lp_solve(float) {g3:.1f} us -> {g3 / max(s3r, s3):.1f}x faster "
        f"(target >= 10x): {'PASS' if g3 / max(s3r, s3) >= 10 else 'FAIL'}"
    )
    print(
        f"  solve_batch of 10,000 3x3 games: {b3:.3f} us/game (target <= 1): "
        f"{'PASS' if b3 <= 1.0 else 'FAIL'}"
    )
    s2r = table[("gutree solve", (2, 2))]
    print(
        f"  single 2x2 solve: {s2r:.1f} us random, {s2:.1f} us without saddle point "
        f"(target <= 8): {'PASS' if max(s2, s2r) <= 8 else 'FAIL'}"
    )
    print(f"  solve_batch of 25 3x3 games (one tree level): {small:.1f} us per call")


if __name__ == "__main__":
    main()

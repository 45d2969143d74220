"""Benchmark of the Explore GUT (issue 3, acceptance 2), all in one run, with ratios.

1. one full Explore GUT decision (41 units) with ``map``: end to end from a knowledge
   summary (``decide_explore``), and the tree call alone on prepared features;
2. 25 explorers deciding individually (NC: each with its own summary) in one batched call;
3. the naive approach: one pygambit ``lp_solve`` per unit (41 solves, payoffs given);
4. the paper's complexity claim: the same decision as one flat game, 18 explorer plans
   (2 x 3 x 3) x 12 alien plans (2 x 3 x 2). The payoff of a plan pair is the sum of its
   three level payoffs along its path, each level divided by the largest |payoff| among
   that level's units (so no level wins by its units alone): ``W/s1 + (-E)/s2 + (-H)/s3``.
   Solved with ``gutree.games.solve`` and with pygambit; time and chosen plan (the most
   probable explorer plan) compared with the tree's.

Run: ``.venv/bin/python benchmarks/bench_tree.py [--repeats N]``.
"""

from __future__ import annotations

import argparse
import itertools
import statistics
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gutree.domain.explore.gut.features import explore_features
from gutree.domain.explore.gut.levels import build_explore_gut, decide_explore
from gutree.domain.explore.gut.summary import KnowledgeSummary, load_summaries, stack
from gutree.games import solve
from gutree.needs import NeedsConfig

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "summary.json"


def median_time(fn: Callable[[], object], repeats: int, inner: int = 1) -> float:
    """Median over ``repeats`` of the mean time of ``inner`` calls, in seconds."""
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(inner):
            fn()
        times.append((time.perf_counter() - t0) / inner)
    return statistics.median(times)


def nc_summaries(rng: np.random.Generator, n: int = 25, m: int = 25) -> list[KnowledgeSummary]:
    """Each of n explorers knows itself and the aliens within 30 units (at least one)."""
    ex = rng.uniform(0, 60, (n, 2))
    al = rng.uniform(20, 80, (m, 2))
    out = []
    for i in range(n):
        d = np.hypot(*(al - ex[i]).T)
        seen = np.flatnonzero(d <= 30.0)
        if seen.size == 0:
            seen = np.array([int(np.argmin(d))])
        out.append(
            KnowledgeSummary.from_dict(
                {
                    "self_id": i,
                    "explorers": [
                        {
                            "id": i,
                            "x": float(ex[i, 0]),
                            "y": float(ex[i, 1]),
                            "hp": float(rng.uniform(20, 100)),
                            "energy": float(rng.uniform(20, 100)),
                        }
                    ],
                    "aliens": [
                        {
                            "id": 100 + int(j),
                            "x": float(al[j, 0]),
                            "y": float(al[j, 1]),
                            "hp": float(rng.uniform(20, 100)),
                            "energy": float(rng.uniform(20, 100)),
                        }
                        for j in seen
                    ],
                }
            )
        )
    return out


def gambit_solve(a: np.ndarray) -> np.ndarray:
    import pygambit

    g = pygambit.StrategicGame.from_arrays(a, -a)
    res = pygambit.nash.lp_solve(g, rational=False)
    p1 = next(iter(g.players))
    return np.array([float(q) for _, q in res.equilibrium[p1]])


def flat_payoffs(payoffs: list[np.ndarray], gut_paths: list[np.ndarray]) -> np.ndarray:
    """The 18 x 12 flat game from the tree's unit payoffs (see the module docstring)."""
    w, e, h = (p[0] for p in payoffs)  # (1,2,2), (4,3,3), (36,3,2)
    s = [max(float(np.max(np.abs(p))), 1e-12) for p in (w, e, h)]
    unit2 = {tuple(p.reshape(-1)): u for u, p in enumerate(gut_paths[1])}
    unit3 = {tuple(p.reshape(-1)): u for u, p in enumerate(gut_paths[2])}
    flat = np.zeros((18, 12))
    plans_e = list(itertools.product(range(2), range(3), range(3)))
    plans_a = list(itertools.product(range(2), range(3), range(2)))
    for i, (g1, g2, g3) in enumerate(plans_e):
        for j, (k1, k2, k3) in enumerate(plans_a):
            u2 = unit2[(g1, k1)]
            u3 = unit3[(g1, k1, g2, k2)]
            flat[i, j] = w[0, g1, k1] / s[0] + e[u2, g2, k2] / s[1] + h[u3, g3, k3] / s[2]
    return flat


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=200)
    args = parser.parse_args()
    reps = args.repeats
    cfg = NeedsConfig()
    (summary,) = load_summaries(EXAMPLE)
    gut = build_explore_gut(cfg)
    feats = explore_features(stack([summary]), cfg)
    nc = nc_summaries(np.random.default_rng(np.random.SeedSequence(2026)))
    nc_feats = explore_features(stack(nc), cfg)

    t_one = median_time(lambda: decide_explore([summary], cfg), reps, 20)
    t_tree = median_time(lambda: gut.decide(feats, 1, "map"), reps, 20)
    t_feat = median_time(lambda: explore_features(stack([summary]), cfg), reps, 20)
    t_nc = median_time(lambda: decide_explore(nc, cfg), max(reps // 4, 10), 5)
    t_nc_tree = median_time(lambda: gut.decide(nc_feats, len(nc), "map"), max(reps // 4, 10), 5)

    sols = gut.solve_all(feats, 1)
    units = [sol.payoffs[0, u] for sol in sols for u in range(sol.payoffs.shape[1])]
    assert len(units) == gut.node_count() == 41

    def naive() -> None:
        for a in units:
            gambit_solve(np.ascontiguousarray(a))

    t_naive = median_time(naive, max(reps // 20, 5))

    def naive_with_utilities() -> None:
        # the per-unit approach in full: each unit's payoffs computed alone, then solved
        for level_index, level in enumerate(gut.levels):
            level_paths = gut.unit_paths(level_index + 1)
            for u in range(level_paths.shape[0]):
                a = level.utility(feats, 1, level_paths[u : u + 1])[0, 0]
                gambit_solve(np.ascontiguousarray(a))

    t_naive_u = median_time(naive_with_utilities, max(reps // 20, 5))

    paths = [gut.unit_paths(n) for n in (1, 2, 3)]
    flat = flat_payoffs([s.payoffs for s in sols], paths)

    def flat_gutree() -> int:
        ps = [s.payoffs for s in gut.solve_all(explore_features(stack([summary]), cfg), 1)]
        return int(np.argmax(solve(flat_payoffs(ps, paths)).row_strategy))

    t_flat = median_time(flat_gutree, max(reps // 10, 10))
    t_flat_solve = median_time(lambda: solve(flat), reps, 5)
    t_flat_gambit = median_time(lambda: gambit_solve(flat), max(reps // 10, 10))

    (decision,) = decide_explore([summary], cfg)
    assert decision.tree is not None
    tree_plan = decision.tree.rows
    flat_eq = solve(flat)
    plans_e = list(itertools.product(range(2), range(3), range(3)))
    flat_plan = plans_e[int(np.argmax(flat_eq.row_strategy))]
    gambit_plan = plans_e[int(np.argmax(gambit_solve(flat)))]
    labels = [lv.row_labels for lv in gut.levels]

    def name(plan: tuple[int, ...]) -> str:
        return " / ".join(labels[i][g] for i, g in enumerate(plan))

    us = 1e6
    print("Explore GUT benchmark (median times; one process; 2 shared cores)")
    print(f"  one decision, map, end to end (summary -> ExploreDecision): {t_one * us:9.1f} us")
    print(f"    of which the tree call (41 units, 3 solve_batch):         {t_tree * us:9.1f} us")
    print(f"    of which the features (stack + utilities' inputs):        {t_feat * us:9.1f} us")
    print(f"  25 NC decisions, one batched call, end to end:              {t_nc * us:9.1f} us")
    print(f"    of which the tree call (25 x 41 units):                   {t_nc_tree * us:9.1f} us")
    print(f"  naive: 41 pygambit lp_solve calls (payoffs given):          {t_naive * us:9.1f} us")
    print(f"  naive: 41 x (one unit's utility + pygambit lp_solve):       {t_naive_u * us:9.1f} us")
    print(f"  flat 18x12 game, features + all utilities + gutree solve:   {t_flat * us:9.1f} us")
    print(
        f"    flat 18x12 solve alone, gutree.games.solve:               {t_flat_solve * us:9.1f} us"
    )
    print(
        f"    flat 18x12 solve alone, pygambit lp_solve:                "
        f"{t_flat_gambit * us:9.1f} us"
    )
    print("acceptance (issue 3, point 2)")
    print(f"  one decision with map, end to end: {t_one * 1e6:7.1f} us (target <= 200)")
    print(f"  25 individual decisions, batched:  {t_nc * 1e3:7.3f} ms (target <= 2)")
    print(
        f"  per-unit pygambit vs the tree, same inputs (features) and the same 41 "
        f"equilibria: {t_naive_u / t_tree:.1f}x (target >= 50; the tree also runs MAP); "
        f"end to end from the summary: {t_naive_u / t_one:.1f}x"
    )
    print("ratios")
    print(f"  naive pygambit / one GUT decision:        {t_naive / t_one:7.1f}x")
    print(f"  naive pygambit / the tree call alone:     {t_naive / t_tree:7.1f}x")
    print(f"  naive with utilities / one GUT decision:  {t_naive_u / t_one:7.1f}x")
    print(f"  naive with utilities / the tree call:     {t_naive_u / t_tree:7.1f}x")
    print(f"  25 single calls / one batched call (est): {25 * t_one / t_nc:7.1f}x")
    print(f"  flat (gutree) / tree decision:            {t_flat / t_one:7.2f}x")
    print(f"  flat pygambit solve / tree decision:      {t_flat_gambit / t_one:7.2f}x")
    print("chosen plans")
    print(
        f"  tree (MAP):          {name(tree_plan)}   "
        f"joint probability {decision.tree.joint_probability:.3g}"
    )
    print(f"  flat (gutree solve): {name(flat_plan)}   pure: {flat_eq.is_pure}")
    print(f"  flat (pygambit):     {name(gambit_plan)}")
    print(f"  same plan: {tree_plan == flat_plan}")
    rng = np.random.default_rng(np.random.SeedSequence(7))
    states = nc_summaries(rng, 40, 25)
    for sign in ("minus", "plus"):
        c = NeedsConfig(utility_sign=sign)
        g = build_explore_gut(c)
        f = explore_features(stack(states), c)
        tree_rows = [d.rows for d in g.decide(f, len(states), "map")]
        level_payoffs = [s.payoffs for s in g.solve_all(f, len(states))]
        agree = 0
        for b in range(len(states)):
            fp = flat_payoffs([p[b : b + 1] for p in level_payoffs], paths)
            agree += plans_e[int(np.argmax(solve(fp).row_strategy))] == tree_rows[b]
        print(f"  {sign:12s}: flat plan == tree plan on {agree}/{len(states)} random NC states")


if __name__ == "__main__":
    main()

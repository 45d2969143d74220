"""The decision rules over a whole batch: ``map`` (all units), ``greedy`` and ``sample``.

``map`` evaluates every unit of the tree (one utility call and one ``solve_batch`` call per
level for the whole batch), backs the max-products up from the leaves and traces the best
path back from the root. ``greedy`` and ``sample`` descend one path per state: at each
level the utility is asked only for the units on the batch's current paths (the distinct
ones, at most B; exactly one when B = 1) and only each state's own unit is solved.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

import numpy as np
import numpy.typing as npt

from gutree.games.batch import solve_valid_batch
from gutree.games.equilibrium import BatchEquilibrium
from gutree.tree.cp import situation_probabilities
from gutree.tree.decision import Decision, LevelStep, make_step, read_only
from gutree.tree.evaluate import LevelSolution, compute_payoffs
from gutree.tree.map_kernel import map_trace, pack_strategies
from gutree.tree.rules import first_max, first_max_list, map_backup, sample_flat
from gutree.tree.structure import child_index

if TYPE_CHECKING:
    from gutree.tree.level import Level

__all__ = ["decide_map", "decide_path", "map_paths", "rule_paths"]


class GUT(Protocol):
    """What the rules read of a :class:`~gutree.tree.gut.GUT` (which calls them: this
    module does not import it)."""

    @property
    def levels(self) -> tuple[Level, ...]: ...
    def paths(self, level: int) -> npt.NDArray[np.int64]: ...
    def unit_paths(self, level: int | str) -> npt.NDArray[np.int64]: ...
    def solve_all(self, states: object, batch_size: int = 1) -> list[LevelSolution]: ...


def decide_map(gut: GUT, states: object, batch_size: int) -> list[Decision]:
    """MAP decisions for every state of the batch (max-product VE with trace-back).

    The trace-back runs in plain Python for one state and vectorised over the batch for
    several; both apply the same tie rule with the same float operations.
    """
    levels = gut.levels
    sols = gut.solve_all(states, batch_size)
    q, best = map_backup(levels, [s.probs for s in sols])
    tau = best[0][:, 0].tolist()
    if batch_size > 1:
        return _trace_batch(levels, sols, q, tau)
    unit, prefix = 0, 1.0
    steps = []
    for i, level in enumerate(levels):
        s = sols[i]
        qu = q[i][0, unit]
        a = first_max_list(qu.ravel().tolist())
        g, k = divmod(a, level.shape[1])
        probs = s.probs[0, unit]
        steps.append(
            make_step(
                level,
                unit,
                s.payoffs[0, unit],
                s.row_strategies[0, unit],
                s.col_strategies[0, unit],
                float(s.values[0, unit]),
                bool(s.is_pure[0, unit]),
                probs,
                g,
                k,
                read_only(qu * prefix),
            )
        )
        prefix *= float(probs[g, k])
        unit = unit * level.children_per_unit + (a if level.children == "situation" else g)
    return [Decision("map", tuple(steps), prefix, tau[0])]


def _trace_batch(
    levels: tuple[Level, ...],
    sols: list[LevelSolution],
    q: list[npt.NDArray[np.float64]],
    tau: list[float],
) -> list[Decision]:
    batch_size = len(tau)
    bidx = np.arange(batch_size)
    unit = np.zeros(batch_size, dtype=np.intp)
    prefix = np.ones(batch_size)
    per_level = []
    for i, level in enumerate(levels):
        l_i, m_i = level.shape
        s = sols[i]
        qv = q[i][bidx, unit]
        a = first_max(qv.reshape(batch_size, l_i * m_i))[0]
        g, k = np.divmod(a, m_i)
        probs = s.probs[bidx, unit]
        per_level.append(
            (
                unit.tolist(),
                list(read_only(s.payoffs[bidx, unit])),
                list(read_only(s.row_strategies[bidx, unit])),
                list(read_only(s.col_strategies[bidx, unit])),
                s.values[bidx, unit].tolist(),
                s.is_pure[bidx, unit].tolist(),
                list(read_only(probs)),
                g.tolist(),
                k.tolist(),
                list(read_only(qv * prefix[:, None, None])),
            )
        )
        prefix = prefix * probs[bidx, g, k]
        unit = child_index(level, unit, g, k)
    joint = prefix.tolist()
    out = []
    for b in range(batch_size):
        steps = [
            make_step(lv, u[b], pay[b], x[b], y[b], v[b], pu[b], pr[b], g[b], k[b], mm[b])
            for lv, (u, pay, x, y, v, pu, pr, g, k, mm) in zip(levels, per_level, strict=True)
        ]
        out.append(Decision("map", tuple(steps), joint[b], tau[b]))
    return out


def decide_path(
    gut: GUT,
    states: object,
    batch_size: int,
    rule: str,
    rng: np.random.Generator | None,
) -> list[Decision]:
    """``greedy`` (argmax x, argmax y) or ``sample`` (draw from x (x) y) descent."""
    bidx = np.arange(batch_size)
    unit = np.zeros(batch_size, dtype=np.int64)
    prefix = np.ones(batch_size)
    steps: list[list[LevelStep]] = [[] for _ in range(batch_size)]
    for i, level in enumerate(gut.levels):
        mats, eq, x, y = _level_equilibria(gut, i, states, batch_size, unit, bidx)
        probs = read_only(situation_probabilities(x, y))
        g, k = _choose(rule, x, y, probs, rng)
        prefix = prefix * probs[bidx, g, k]
        values = np.asarray(eq.values, dtype=np.float64)
        pure = np.asarray(eq.is_pure, dtype=np.bool_)
        for b in range(batch_size):
            steps[b].append(
                make_step(
                    level,
                    int(unit[b]),
                    mats[b],
                    x[b],
                    y[b],
                    float(values[b]),
                    bool(pure[b]),
                    probs[b],
                    int(g[b]),
                    int(k[b]),
                    None,
                )
            )
        unit = child_index(level, unit, g, k)
    return [Decision(rule, tuple(steps[b]), float(prefix[b])) for b in range(batch_size)]


def _choose(
    rule: str,
    x: npt.NDArray[np.float64],
    y: npt.NDArray[np.float64],
    probs: npt.NDArray[np.float64],
    rng: np.random.Generator | None,
) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]:
    if rule == "greedy":
        return first_max(x)[0].astype(np.int64), first_max(y)[0].astype(np.int64)
    if rng is None:
        raise ValueError("rng: rule 'sample' requires a numpy.random.Generator, got None")
    m_i = y.shape[1]
    uniforms: npt.NDArray[np.float64] = np.asarray(rng.random(x.shape[0]), dtype=np.float64)
    flat = sample_flat(probs, uniforms)
    return flat // m_i, flat % m_i


def map_paths(gut: GUT, states: object, batch_size: int) -> npt.NDArray[np.int64]:
    """The chosen ``(row, col)`` per state and level, ``(B, L, 2)``, of
    :func:`decide_map` (the same choices) without building the decisions: each level's
    payoffs and equilibria as :meth:`GUT.solve_all` computes them (one utility call and
    one ``solve_batch`` a level), then the CP module, the back-up and the trace-back in
    one compiled pass (:func:`~gutree.tree.map_kernel.map_trace`, the same float
    operations as :func:`map_backup` and :func:`first_max`)."""
    xs, ys, shapes = [], [], []
    for i, level in enumerate(gut.levels):
        payoffs = compute_payoffs(level, states, batch_size, gut.unit_paths(i + 1))
        b, u, l_i, m_i = payoffs.shape
        eq = solve_valid_batch(payoffs.reshape(b * u, l_i, m_i))  # checked by compute_payoffs
        xs.append(np.asarray(eq.row_strategies, dtype=np.float64))
        ys.append(np.asarray(eq.col_strategies, dtype=np.float64))
        shapes.append((u, l_i, m_i, level.children == "row"))
    x, y, meta = pack_strategies(xs, ys, shapes)
    out = np.zeros((batch_size, len(shapes), 2), dtype=np.int64)
    map_trace(x, y, meta, batch_size, out)
    return out


def _level_equilibria(
    gut: GUT,
    i: int,
    states: object,
    batch_size: int,
    unit: npt.NDArray[np.int64],
    bidx: npt.NDArray[np.intp],
) -> tuple[npt.NDArray[np.float64], BatchEquilibrium, npt.NDArray[np.float64],
           npt.NDArray[np.float64]]:  # fmt: skip
    """Level ``i``'s game of each state's unit ``unit[b]`` and its equilibrium, for the
    descent rules: ``(mats (B, l, m), eq, x (B, l), y (B, m))``. One payoff computation
    per distinct unit in the batch."""
    level = gut.levels[i]
    l_i, m_i = level.shape
    if batch_size == 1:
        mats = compute_payoffs(level, states, 1, gut.unit_paths(i + 1)[unit])[:, 0]
    else:
        needed = np.unique(unit)
        payoffs = compute_payoffs(level, states, batch_size, gut.unit_paths(i + 1)[needed])
        mats = payoffs[bidx, np.searchsorted(needed, unit)]
    eq = solve_valid_batch(mats)  # compute_payoffs has checked them
    x = np.asarray(eq.row_strategies, dtype=np.float64).reshape(batch_size, l_i)
    y = np.asarray(eq.col_strategies, dtype=np.float64).reshape(batch_size, m_i)
    return read_only(mats), eq, read_only(x), read_only(y)


def rule_paths(
    gut: GUT,
    states: object,
    batch_size: int,
    rule: str,
    rng: np.random.Generator | None,
) -> npt.NDArray[np.int64]:
    """The chosen ``(row, col)`` per state and level, ``(B, L, 2)``, of
    :func:`decide_path` (the same choices and random draws) without the decisions."""
    unit = np.zeros(batch_size, dtype=np.int64)
    bidx = np.arange(batch_size)
    out = np.zeros((batch_size, len(gut.levels), 2), dtype=np.int64)
    for i, level in enumerate(gut.levels):
        _, _, x, y = _level_equilibria(gut, i, states, batch_size, unit, bidx)
        g, k = _choose(rule, x, y, situation_probabilities(x, y), rng)
        out[:, i, 0], out[:, i, 1] = g, k
        unit = child_index(level, unit, g, k)
    return out

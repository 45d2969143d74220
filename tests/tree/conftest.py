"""Tree test kit: random trees with seeded utilities over paths, a brute-force oracle.

The helpers are handed to tests through the ``kit`` fixture (pytest runs with
``--import-mode=importlib``, so test modules cannot import each other).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from functools import lru_cache

import numpy as np
import numpy.typing as npt
import pytest

from gutree.games import solve_batch
from gutree.tree import GUT, Level


def _has_saddle(a: npt.NDArray[np.float64]) -> bool:
    return bool(np.isclose(a.min(axis=1).max(), a.max(axis=0).min()))


@lru_cache(maxsize=200_000)
def path_matrix(
    seed: int, level: int, path: tuple[int, ...], shape: tuple[int, int], mixed_bias: float
) -> npt.NDArray[np.float64]:
    """Payoffs of the unit at ``path`` (flattened (row, col) pairs), a pure function.

    With probability ``mixed_bias`` the matrix is redrawn until it has no saddle point, so
    that most units have a mixed equilibrium.
    """
    key = [seed, level, *(int(v) + 1 for v in path)]
    rng = np.random.default_rng(key)
    a = rng.normal(size=shape)
    if min(shape) > 1 and rng.random() < mixed_bias:
        while _has_saddle(a):
            a = rng.normal(size=shape)
    a.setflags(write=False)
    return a


def make_utility(  # type: ignore[no-untyped-def]
    seed: int,
    level: int,
    shape: tuple[int, int],
    mixed_bias: float = 0.8,
    row_levels: Sequence[int] = (),
):
    """A utility: base payoffs from the path; state ``s`` scales them by ``1 + s`` and
    adds ``s`` times a second path matrix (so different states decide differently).

    The col entries of the ancestor levels in ``row_levels`` (``children="row"``) are
    ignored, as the contract requires.
    """
    ignore = [2 * j + 1 for j in row_levels if j < level]

    def utility(
        states: object, batch_size: int, paths: npt.NDArray[np.int64]
    ) -> npt.NDArray[np.float64]:
        s = np.zeros(batch_size) if states is None else np.asarray(states, dtype=float)
        assert s.shape == (batch_size,)
        out = np.empty((batch_size, paths.shape[0], *shape))
        for u, p in enumerate(paths):
            q = p.ravel().copy()
            q[ignore] = -1
            flat = tuple(int(v) for v in q)
            base = path_matrix(seed, level, flat, shape, mixed_bias)
            other = path_matrix(seed + 7919, level, flat, shape, 0.0)
            out[:, u] = base[None] * (1.0 + s[:, None, None]) + s[:, None, None] * other[None]
        return out

    return utility


def random_shapes(rng: np.random.Generator, max_nodes: int = 250) -> list[tuple[int, int]]:
    """2 to 4 levels of shapes in {2, 3} x {2, 3}, rejecting trees above ``max_nodes``."""
    while True:
        w = int(rng.integers(2, 5))
        shapes = [(int(rng.integers(2, 4)), int(rng.integers(2, 4))) for _ in range(w)]
        total, width = 0, 1
        for l_i, m_i in shapes:
            total += width
            width *= l_i * m_i
        if total <= max_nodes:
            return shapes


def make_gut(
    seed: int,
    shapes: Sequence[tuple[int, int]],
    children: Sequence[str] | None = None,
    mixed_bias: float = 0.8,
) -> GUT:
    """A GUT with seeded utilities over paths."""
    children = children or ["situation"] * len(shapes)
    row_levels = [j for j, c in enumerate(children) if c == "row"]
    levels = [
        Level(
            f"L{i}",
            tuple(f"r{j}" for j in range(l_i)),
            tuple(f"c{j}" for j in range(m_i)),
            make_utility(seed, i, (l_i, m_i), mixed_bias, row_levels),
            children=children[i],  # type: ignore[arg-type]
        )
        for i, (l_i, m_i) in enumerate(shapes)
    ]
    return GUT(levels)


def brute_force(gut: GUT, state: float | None = None):  # type: ignore[no-untyped-def]
    """Enumerate every complete path independently of the tree's own bookkeeping.

    The prefixes of each level are enumerated with ``itertools.product``; each level's
    prefixes are evaluated with the level's utility and solved with ``solve_batch``; the
    joint probability of each complete path is the product of ``x_g * y_k`` along it.

    Returns
    -------
    (paths, probs, n_units, n_mixed)
        paths: list of tuples of (g, k) per level, in lexicographic order.
    """
    levels = gut.levels
    states = None if state is None else np.array([state])
    situations = [list(itertools.product(range(lv.shape[0]), range(lv.shape[1]))) for lv in levels]
    tables: list[dict[tuple[tuple[int, int], ...], tuple[np.ndarray, np.ndarray]]] = []
    n_units = n_mixed = 0
    for i, level in enumerate(levels):
        # the distinct units: a row-children ancestor contributes (g, -1) to the key
        keys = sorted(
            {
                tuple(
                    (g, -1 if levels[j].children == "row" else k) for j, (g, k) in enumerate(prefix)
                )
                for prefix in itertools.product(*situations[:i])
            }
        )
        paths = np.array(keys, dtype=np.int64).reshape(len(keys), i, 2)
        payoffs = level.utility(states, 1, paths)[0]
        eq = solve_batch(payoffs)
        n_units += len(keys)
        n_mixed += int((~eq.is_pure).sum())
        tables.append(
            {key: (eq.row_strategies[n], eq.col_strategies[n]) for n, key in enumerate(keys)}
        )
    out_paths, out_probs = [], []
    for full in itertools.product(*situations):
        prob = 1.0
        for i in range(len(levels)):
            key = tuple(
                (g, -1 if levels[j].children == "row" else k) for j, (g, k) in enumerate(full[:i])
            )
            x, y = tables[i][key]
            g, k = full[i]
            prob *= float(x[g]) * float(y[k])
        out_paths.append(full)
        out_probs.append(prob)
    return out_paths, np.array(out_probs), n_units, n_mixed


def lexicographic_map(paths: list, probs: npt.NDArray[np.float64]) -> tuple:  # type: ignore[type-arg]
    """The first path (lexicographic order) whose probability is within 1e-12 of the max."""
    mx = probs.max()
    idx = int(np.argmax(probs >= mx * (1 - 1e-12)))
    return paths[idx]


class Kit:
    """Namespace of the helpers above, for the ``kit`` fixture."""

    path_matrix = staticmethod(path_matrix)
    make_utility = staticmethod(make_utility)
    random_shapes = staticmethod(random_shapes)
    make_gut = staticmethod(make_gut)
    brute_force = staticmethod(brute_force)
    lexicographic_map = staticmethod(lexicographic_map)


@pytest.fixture
def kit() -> type[Kit]:
    """The tree test kit."""
    return Kit

"""The static shape of a GUT: units per level, their situation paths and child indices.

Levels are numbered ``1..w`` (level ``n`` at position ``n - 1`` of the sequences here).
Units of level ``n`` are numbered ``0..U_n-1`` in the order of their paths. The child of
unit ``u`` reached through situation ``(g, k)`` of a level of shape ``(l, m)`` is

- ``u * l * m + g * m + k`` when the level has ``children="situation"``;
- ``u * l + g`` when it has ``children="row"`` (the col entry of the path is ``-1``).

So ``U_1 = 1`` and ``U_{n+1} = U_n * l_n * m_n`` (or ``U_n * l_n``), which gives the paper's
node count ``N = 1 + l1*m1 + (l1*l2)*(m1*m2) + ...`` for the full form.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from gutree.tree.level import Level

__all__ = ["child_index", "level_paths", "node_count_formula", "units_per_level"]


def units_per_level(levels: Sequence[Level]) -> tuple[int, ...]:
    """Number of units ``U_i`` of each level of the full tree."""
    counts = [1]
    for level in levels[:-1]:
        counts.append(counts[-1] * level.children_per_unit)
    return tuple(counts)


def node_count_formula(shapes: Sequence[tuple[int, int]]) -> int:
    """The paper's node count ``N = 1 + l1*m1 + (l1*l2)*(m1*m2) + ...`` (full form).

    Parameters
    ----------
    shapes
        ``(l_i, m_i)`` of each level, top first.
    """
    total, prod_l, prod_m = 0, 1, 1
    for l_i, m_i in shapes:
        total += prod_l * prod_m
        prod_l *= l_i
        prod_m *= m_i
    return total


def level_paths(levels: Sequence[Level]) -> tuple[npt.NDArray[np.int64], ...]:
    """Situation paths of every unit of every level: level ``n`` (position ``n - 1``)
    gives ``(U_n, n - 1, 2)``."""
    paths: list[npt.NDArray[np.int64]] = [np.zeros((1, 0, 2), dtype=np.int64)]
    for level in levels[:-1]:
        prev = paths[-1]
        l_i, m_i = level.shape
        if level.children == "situation":
            g, k = np.meshgrid(np.arange(l_i), np.arange(m_i), indexing="ij")
            sit = np.stack([g.ravel(), k.ravel()], axis=1)
        else:
            sit = np.stack([np.arange(l_i), np.full(l_i, -1)], axis=1)
        n_prev, n_sit = prev.shape[0], sit.shape[0]
        head = np.repeat(prev, n_sit, axis=0)
        tail = np.tile(sit, (n_prev, 1))[:, None, :]
        paths.append(np.concatenate([head, tail], axis=1).astype(np.int64))
    for p in paths:
        p.setflags(write=False)
    return tuple(paths)


def child_index(
    level: Level,
    unit: npt.NDArray[np.int64],
    row: npt.NDArray[np.int64],
    col: npt.NDArray[np.int64],
) -> npt.NDArray[np.int64]:
    """Index (in the next level) of the child of ``unit`` reached through ``(row, col)``."""
    l_i, m_i = level.shape
    if level.children == "situation":
        return unit * (l_i * m_i) + row * m_i + col
    return unit * l_i + row

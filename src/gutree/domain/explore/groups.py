"""The group split of an order builder: which explorers engage which ranked target.

An order that splits the team into ``g`` groups engages the ``g`` first-ranked targets,
group ``i`` the ``i``-th; :func:`assign_groups` says who is in each group. It is a rule of
the policies' orders (the paper says explorers "form groups" without a rule), not of the
tick loop: the paper's policies (``gutree.policies.orders``) and the baseline
``NearestExplorers`` call it when they build orders (``docs/explore-domain.md``, "Groups
and targets").
"""

from __future__ import annotations

import numpy as np

from gutree.domain.explore.codes import BoolArray, FloatArray, IntArray


def assign_groups(positions: FloatArray, alive: BoolArray, targets: FloatArray) -> IntArray:
    """Split living explorers into ``g = len(targets)`` groups, group i for target i.

    Rule: group sizes differ by at most one, larger groups first (``ceil`` then
    ``floor`` of ``n_alive / g``); for i = 0, 1, ... group i takes the still unassigned
    living explorers nearest to target i (ties to the lower index). Dead explorers get
    group 0.

    Parameters
    ----------
    positions : (n_e, 2)
    alive : (n_e,) bool
    targets : (g, 2), g in {1, 2, 3}
        Positions of the ranked targets (i-th ranked target first).

    Returns
    -------
    (n_e,) int64 group index.
    """
    g = int(targets.shape[0])
    if g < 1:
        raise ValueError(f"assign_groups: targets must have 1 to 3 rows, got {g}")
    group = np.zeros(positions.shape[0], dtype=np.int64)
    free = np.flatnonzero(alive)
    n = free.size
    sizes = [n // g + (1 if i < n % g else 0) for i in range(g)]
    for i in range(g):
        if free.size == 0:
            break
        d = np.hypot(*(positions[free] - targets[i]).T)
        take = np.argsort(d, kind="stable")[: sizes[i]]
        group[free[take]] = i
        free = np.delete(free, take)
    return group


__all__ = ["assign_groups"]

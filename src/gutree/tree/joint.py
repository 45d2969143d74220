"""The full joint distribution over complete situation paths (for research and tests)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gutree.tree.decision import read_only
from gutree.tree.gut import GUT
from gutree.tree.structure import child_index

__all__ = ["JointDistribution", "JointPath", "joint_distribution"]


@dataclass(frozen=True)
class JointPath:
    """One complete path of a :class:`JointDistribution`, labelled.

    Attributes
    ----------
    index
        Its position in :attr:`JointDistribution.paths`.
    path
        The ``(row, col)`` situation at each level, top first (as ``Decision.path``).
    choices
        The ``(row_choice, col_choice)`` labels at each level (as ``Decision.choices``).
    probability
        Its joint probability.
    """

    index: int
    path: tuple[tuple[int, int], ...]
    choices: tuple[tuple[str, str], ...]
    probability: float


@dataclass(frozen=True, eq=False)
class JointDistribution:
    """All complete paths of one state's tree and their joint probabilities.

    Attributes
    ----------
    paths
        int ``(P, w, 2)``: the ``(row, col)`` situation at each level, in row-major
        lexicographic order (level 1 first), ``P = prod_i l_i * m_i``.
    probabilities
        ``(P,)``: ``prod_i x_g y_k`` along each path; sums to 1.
    units
        int ``(P, w)``: the unit visited at each level.
    labels
        Each level's ``(row_labels, col_labels)``, top first.

    The arrays are read-only.
    """

    paths: npt.NDArray[np.int64]
    probabilities: npt.NDArray[np.float64]
    units: npt.NDArray[np.int64]
    labels: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...]

    def path(self, index: int) -> JointPath:
        """The path at ``index``, with its labels and probability."""
        steps = self.paths[index].tolist()
        return JointPath(
            index=int(index),
            path=tuple((int(g), int(k)) for g, k in steps),
            choices=tuple(
                (rows[g], cols[k]) for (g, k), (rows, cols) in zip(steps, self.labels, strict=True)
            ),
            probability=float(self.probabilities[index]),
        )

    def most_probable(self) -> JointPath:
        """The most probable path, labelled (first in path order on ties within 1e-12):
        the MAP decision's ``path`` and ``choices``."""
        mx = float(self.probabilities.max())
        return self.path(int(np.argmax(self.probabilities >= mx - 1e-12 * abs(mx))))


def joint_distribution(gut: GUT, state: object) -> JointDistribution:
    """Enumerate every complete path for a batch holding one state (``batch_size=1``)."""
    sols = gut.solve_all(state, 1)
    probs = np.ones(1)
    unit = np.zeros(1, dtype=np.int64)
    paths = np.zeros((1, 0, 2), dtype=np.int64)
    units = np.zeros((1, 0), dtype=np.int64)
    for level, sol in zip(gut.levels, sols, strict=True):
        l_i, m_i = level.shape
        n = probs.shape[0]
        p = sol.probs[0, unit].reshape(n, l_i * m_i)
        g, k = np.divmod(np.arange(l_i * m_i), m_i)
        new_probs = (probs[:, None] * p).ravel()
        rep_unit = np.repeat(unit, l_i * m_i)
        gg, kk = np.tile(g, n), np.tile(k, n)
        sit = np.stack([gg, kk], axis=1)[:, None, :]
        paths = np.concatenate([np.repeat(paths, l_i * m_i, axis=0), sit], axis=1)
        units = np.concatenate([np.repeat(units, l_i * m_i, axis=0), rep_unit[:, None]], axis=1)
        probs = new_probs
        unit = child_index(level, rep_unit, gg, kk)
    labels = tuple((lv.row_labels, lv.col_labels) for lv in gut.levels)
    return JointDistribution(
        read_only(paths.astype(np.int64)), read_only(probs), read_only(units.astype(np.int64)),
        labels,
    )  # fmt: skip

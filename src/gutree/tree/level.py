"""One level of a Game-theoretic Utility Tree: labelled strategies and a utility function.

A level describes every computation unit at one depth of the tree. All of them share the
deciding side's (row player, maximiser) and the adversary's (column player) strategy
labels; the payoff matrix of each unit is computed by the level's utility function from the
batch of states and the situation path leading to that unit.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np
import numpy.typing as npt

__all__ = ["CHILDREN_MODES", "Children", "Level", "UtilityFunction", "check_labels"]

Children = Literal["situation", "row"]
CHILDREN_MODES: tuple[str, ...] = ("situation", "row")


class UtilityFunction(Protocol):
    """Payoffs of the requested units of one level, for a batch of states.

    Parameters
    ----------
    states
        The batch of states, opaque to the tree (the domain's batched summary).
    batch_size
        B, the number of states in ``states``.
    paths
        int array of shape ``(U, i, 2)``: for each of the U requested units of level ``i``,
        the ``(row, col)`` situation chosen at each ancestor level 0..i-1 (shape ``(U, 0, 2)``
        at level 0). Where an ancestor level has ``children="row"`` its col entry is ``-1``
        (the child does not depend on it).

    Returns
    -------
    numpy.ndarray
        float array of shape ``(B, U, l_i, m_i)``: row player's (maximiser's) payoffs.
    """

    def __call__(
        self, states: object, batch_size: int, paths: npt.NDArray[np.int64]
    ) -> npt.NDArray[np.float64]:
        """Return the ``(B, U, l_i, m_i)`` payoff matrices of the requested units."""


def check_labels(name: str, side: str, labels: Sequence[str]) -> tuple[str, ...]:
    """Validate one side's strategy labels and return them as a tuple.

    Raises
    ------
    ValueError
        ``Level 'NAME'.SIDE_labels: must be a non-empty sequence of strings, got ...``,
        ``... label N must be a non-empty string, got ...`` or ``... duplicate label 'X'``.
    """
    field = f"Level {name!r}.{side}_labels"
    if isinstance(labels, str) or not isinstance(labels, Sequence) or len(labels) == 0:
        raise ValueError(f"{field}: must be a non-empty sequence of strings, got {labels!r}")
    out = tuple(labels)
    for n, lab in enumerate(out):
        if not isinstance(lab, str) or lab == "":
            raise ValueError(f"{field}: label {n} must be a non-empty string, got {lab!r}")
    seen: set[str] = set()
    for lab in out:
        if lab in seen:
            raise ValueError(f"{field}: duplicate label {lab!r}")
        seen.add(lab)
    return out


@dataclass(frozen=True)
class Level:
    """One level of a GUT.

    Parameters
    ----------
    name
        Non-empty name of the level (for example ``"what"``).
    row_labels
        Labels of the deciding side's strategies (row player, maximiser), ``l_i`` of them.
    col_labels
        Labels of the adversary's strategies (column player), ``m_i`` of them.
    utility
        A :class:`UtilityFunction` computing the payoffs of the requested units.
    children
        ``"situation"`` (default, the paper's full form): each situation ``(g, k)`` of a unit
        has its own child unit at the next level. ``"row"`` (the authors' simplification):
        the child depends only on the row strategy ``g``, one child per row. Ignored on the
        last level.
    """

    name: str
    row_labels: tuple[str, ...]
    col_labels: tuple[str, ...]
    utility: UtilityFunction
    children: Children = "situation"
    _shape: tuple[int, int] = field(init=False, repr=False, compare=False, default=(0, 0))
    _per_unit: int = field(init=False, repr=False, compare=False, default=0)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or self.name == "":
            raise ValueError(f"Level.name: must be a non-empty string, got {self.name!r}")
        object.__setattr__(self, "row_labels", check_labels(self.name, "row", self.row_labels))
        object.__setattr__(self, "col_labels", check_labels(self.name, "col", self.col_labels))
        if not callable(self.utility):
            raise ValueError(f"Level {self.name!r}.utility: must be callable, got {self.utility!r}")
        if self.children not in CHILDREN_MODES:
            raise ValueError(
                f"Level {self.name!r}.children: must be one of 'situation', 'row', "
                f"got {self.children!r}"
            )
        l_i, m_i = len(self.row_labels), len(self.col_labels)
        object.__setattr__(self, "_shape", (l_i, m_i))
        object.__setattr__(self, "_per_unit", l_i * m_i if self.children == "situation" else l_i)

    @property
    def shape(self) -> tuple[int, int]:
        """``(l_i, m_i)``: the number of row and column strategies."""
        return self._shape

    @property
    def children_per_unit(self) -> int:
        """Number of child units each unit of this level has (if a next level exists)."""
        return self._per_unit

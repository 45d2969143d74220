"""One level of a Game-theoretic Utility Tree: labelled strategies and a utility function.

A level describes every computation unit at one depth of the tree. All of them share the
deciding side's (row player, maximiser) and the adversary's (column player) strategy
labels; the payoff matrix of each unit is computed by the level's utility function from the
batch of states and the situation path leading to that unit.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np
import numpy.typing as npt

__all__ = [
    "CHILDREN_MODES",
    "Children",
    "Level",
    "UtilityFunction",
    "check_labels",
    "constant_utility",
]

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
        int array of shape ``(U, n - 1, 2)`` for the U requested units of level ``n``
        (levels are numbered 1..w, top first): ``paths[u, j - 1]`` is the ``(row, col)``
        situation chosen at ancestor level ``j``, for ``j = 1..n-1`` (shape ``(U, 0, 2)``
        at level 1). Where an ancestor level has ``children="row"`` its col entry is
        ``-1`` (the child does not depend on it).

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


def constant_utility(
    payoff: npt.ArrayLike | Callable[[tuple[tuple[int, int], ...]], npt.ArrayLike],
) -> UtilityFunction:
    """A utility whose payoffs do not depend on the state.

    ``payoff`` is an ``(l, m)`` matrix, the same for every unit of the level, or a
    function of a unit's situation path (``((row, col), ...)`` at the levels above, top
    first; ``()`` at level 1) returning that unit's ``(l, m)`` matrix, called once per
    distinct path and cached. The utility broadcasts to ``(B, U, l, m)`` (read-only, no
    copy per state), so ``Level("what", rows, cols, constant_utility([[3, -1], [-2, 4]]))``
    needs no array code. A matrix that is not 2-D, or not finite, is a ``ValueError`` when
    the level is first evaluated (the shape against the level's labels then too).
    """
    if callable(payoff):
        by_path = payoff
        cache: dict[tuple[tuple[int, int], ...], npt.NDArray[np.float64]] = {}

        def per_path(
            states: object, batch_size: int, paths: npt.NDArray[np.int64]
        ) -> npt.NDArray[np.float64]:
            del states
            mats = []
            for row in paths.tolist():
                key = tuple((int(g), int(k)) for g, k in row)
                if key not in cache:
                    cache[key] = _matrix(by_path(key), f"payoff{key}")
                mats.append(cache[key])
            stacked = np.stack(mats) if mats else np.zeros((0, 0, 0))
            return np.broadcast_to(stacked, (batch_size, *stacked.shape))

        return per_path
    matrix = _matrix(payoff, "payoff")

    def constant(
        states: object, batch_size: int, paths: npt.NDArray[np.int64]
    ) -> npt.NDArray[np.float64]:
        del states
        return np.broadcast_to(matrix, (batch_size, paths.shape[0], *matrix.shape))

    return constant


def _matrix(values: npt.ArrayLike, name: str) -> npt.NDArray[np.float64]:
    """``values`` as a read-only finite 2-D float matrix, else a one-line ValueError."""
    try:
        m = np.array(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"constant_utility: {name} must be a 2-D matrix of numbers") from None
    if m.ndim != 2 or 0 in m.shape:
        raise ValueError(f"constant_utility: {name} must be a non-empty 2-D matrix, "
                         f"got shape {m.shape}")  # fmt: skip
    if not np.isfinite(m).all():
        raise ValueError(f"constant_utility: {name} must be finite (no NaN or inf)")
    m.flags.writeable = False
    return m

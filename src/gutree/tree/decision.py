"""The record of a GUT decision: what was chosen at each level, and why.

A :class:`Decision` holds, for every level on the chosen path, a :class:`LevelStep` with the
unit's payoff matrix, its equilibrium, the CP module's situation probabilities and the
chosen situation. ``explain()`` renders it as text, ``to_dict()`` as JSON-ready data and
``Decision.from_dict`` reads that data back.

Words: a level's **labels** (``row_labels``, ``col_labels``) are all its strategies, on
:class:`~gutree.tree.Level` and :class:`LevelStep` alike; a **choice** is the strategy
chosen (``LevelStep.row_choice``, ``Decision.row_choices``, ``Decision.choices``). Every
array of a step is read-only.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from gutree.tree.explain import explain_decision

if TYPE_CHECKING:
    from gutree.tree.level import Level

__all__ = ["Decision", "LevelStep", "make_step", "read_only"]

_STEP_KEYS = (
    "level",
    "unit",
    "row_labels",
    "col_labels",
    "payoff",
    "row_strategy",
    "col_strategy",
    "value",
    "is_pure",
    "situation_probs",
    "row",
    "col",
    "max_marginals",
)
_DECISION_KEYS = ("rule", "steps", "joint_probability", "map_probability")


def _renamed(old: str, new: str) -> None:
    warnings.warn(f"{old} is renamed {new} (a level's labels are all its strategies, "
                  "a choice is the one chosen)", DeprecationWarning, stacklevel=3)  # fmt: skip


def read_only(array: npt.NDArray[Any]) -> npt.NDArray[Any]:
    """A read-only view of ``array`` (the array itself stays as it was)."""
    view = array.view()
    view.flags.writeable = False
    return view


def _reject_unknown(name: str, data: Mapping[str, Any], allowed: tuple[str, ...]) -> None:
    unknown = sorted(set(data) - set(allowed))
    if unknown:
        raise ValueError(f"{name}.from_dict: unknown key(s) {unknown}; allowed: {list(allowed)}")
    missing = [k for k in allowed if k not in data]
    if missing:
        raise ValueError(f"{name}.from_dict: missing key(s) {missing}")


@dataclass(frozen=True, eq=False)
class LevelStep:
    """One visited unit on the chosen path.

    Attributes
    ----------
    level
        The level's name.
    unit
        Index of the unit within its level (see :mod:`gutree.tree.structure`).
    row_labels, col_labels
        All the level's strategy labels (row: deciding side, maximiser; col: adversary);
        the chosen ones are :attr:`row_choice` and :attr:`col_choice`.
    payoff
        ``(l, m)`` payoff matrix of the unit (row player's payoff).
    row_strategy, col_strategy
        The unit's equilibrium strategies ``x`` ``(l,)`` and ``y`` ``(m,)``.
    value
        The game value.
    is_pure
        Whether the equilibrium is pure.
    situation_probs
        ``(l, m)`` CP module output ``x_g * y_k``.
    row, col
        The chosen situation ``(g, k)``.
    max_marginals
        MAP only, else ``None``: ``(l, m)`` probability of the most probable complete path
        that follows the chosen ancestors and then takes ``(g, k)`` here (at level 1 this is
        the paper's max-marginal ``MaxMarg_P(x_1)``).
    """

    level: str
    unit: int
    row_labels: tuple[str, ...]
    col_labels: tuple[str, ...]
    payoff: npt.NDArray[np.float64]
    row_strategy: npt.NDArray[np.float64]
    col_strategy: npt.NDArray[np.float64]
    value: float
    is_pure: bool
    situation_probs: npt.NDArray[np.float64]
    row: int
    col: int
    max_marginals: npt.NDArray[np.float64] | None = None

    @property
    def row_choice(self) -> str:
        """Label of the chosen row strategy (``row_labels[row]``)."""
        return self.row_labels[self.row]

    @property
    def col_choice(self) -> str:
        """Label of the chosen column strategy (``col_labels[col]``)."""
        return self.col_labels[self.col]

    @property
    def row_label(self) -> str:
        """Deprecated name of :attr:`row_choice`."""
        _renamed("LevelStep.row_label", "LevelStep.row_choice")
        return self.row_choice

    @property
    def col_label(self) -> str:
        """Deprecated name of :attr:`col_choice`."""
        _renamed("LevelStep.col_label", "LevelStep.col_choice")
        return self.col_choice

    @property
    def probability(self) -> float:
        """``P(chosen situation | parent situation)``."""
        return float(self.situation_probs[self.row, self.col])

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (lists, floats, ints, str, bool, None)."""
        mm = self.max_marginals
        return {
            "level": self.level,
            "unit": int(self.unit),
            "row_labels": list(self.row_labels),
            "col_labels": list(self.col_labels),
            "payoff": np.asarray(self.payoff, dtype=float).tolist(),
            "row_strategy": np.asarray(self.row_strategy, dtype=float).tolist(),
            "col_strategy": np.asarray(self.col_strategy, dtype=float).tolist(),
            "value": float(self.value),
            "is_pure": bool(self.is_pure),
            "situation_probs": np.asarray(self.situation_probs, dtype=float).tolist(),
            "row": int(self.row),
            "col": int(self.col),
            "max_marginals": None if mm is None else np.asarray(mm, dtype=float).tolist(),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> LevelStep:
        """Inverse of :meth:`to_dict`; rejects unknown or missing keys."""
        _reject_unknown("LevelStep", data, _STEP_KEYS)
        mm = data["max_marginals"]
        shape = (len(data["row_labels"]), len(data["col_labels"]))
        for key in ("payoff", "situation_probs") + (("max_marginals",) if mm is not None else ()):
            got = np.shape(data[key])
            if got != shape:
                raise ValueError(f"LevelStep.from_dict: {key} must have shape {shape}, got {got}")
        for key, n in (("row_strategy", shape[0]), ("col_strategy", shape[1])):
            if np.shape(data[key]) != (n,):
                raise ValueError(f"LevelStep.from_dict: {key} must have length {n}")
        for key, n in (("row", shape[0]), ("col", shape[1])):
            if not 0 <= int(data[key]) < n:
                raise ValueError(
                    f"LevelStep.from_dict: {key} must be in [0, {n - 1}], got {data[key]}"
                )
        return cls(
            level=str(data["level"]),
            unit=int(data["unit"]),
            row_labels=tuple(str(s) for s in data["row_labels"]),
            col_labels=tuple(str(s) for s in data["col_labels"]),
            payoff=_array(data["payoff"]),
            row_strategy=_array(data["row_strategy"]),
            col_strategy=_array(data["col_strategy"]),
            value=float(data["value"]),
            is_pure=bool(data["is_pure"]),
            situation_probs=_array(data["situation_probs"]),
            row=int(data["row"]),
            col=int(data["col"]),
            max_marginals=None if mm is None else _array(mm),
        )


def _array(values: Any) -> npt.NDArray[np.float64]:
    return read_only(np.array(values, dtype=np.float64))


def make_step(
    level: Level,
    unit: int,
    payoff: npt.NDArray[np.float64],
    row_strategy: npt.NDArray[np.float64],
    col_strategy: npt.NDArray[np.float64],
    value: float,
    is_pure: bool,
    situation_probs: npt.NDArray[np.float64],
    row: int,
    col: int,
    max_marginals: npt.NDArray[np.float64] | None,
) -> LevelStep:
    """Build a :class:`LevelStep` quickly (the decision rules' hot path).

    Equivalent to ``LevelStep(level.name, unit, level.row_labels, level.col_labels, ...)``
    with already-validated values (and arrays already read-only: views of the batch's
    read-only arrays); it fills the instance dict in one call instead of the frozen
    dataclass's thirteen ``object.__setattr__`` calls.
    """
    step = object.__new__(LevelStep)
    step.__dict__.update(
        level=level.name,
        unit=unit,
        row_labels=level.row_labels,
        col_labels=level.col_labels,
        payoff=payoff,
        row_strategy=row_strategy,
        col_strategy=col_strategy,
        value=value,
        is_pure=is_pure,
        situation_probs=situation_probs,
        row=row,
        col=col,
        max_marginals=max_marginals,
    )
    return step


@dataclass(frozen=True, eq=False)
class Decision:
    """A GUT decision for one state.

    Attributes
    ----------
    rule
        ``"map"``, ``"greedy"`` or ``"sample"``.
    steps
        One :class:`LevelStep` per level, top first.
    joint_probability
        Product of the chosen situations' probabilities (the paper's joint probability).
    map_probability
        MAP only, else ``None``: ``tau``, the probability of the most probable assignment
        (equal to ``joint_probability`` up to rounding).
    """

    rule: str
    steps: tuple[LevelStep, ...]
    joint_probability: float
    map_probability: float | None = None

    @property
    def path(self) -> tuple[tuple[int, int], ...]:
        """Chosen ``(row, col)`` indices per level."""
        return tuple((s.row, s.col) for s in self.steps)

    @property
    def choices(self) -> tuple[tuple[str, str], ...]:
        """Chosen ``(row_choice, col_choice)`` labels per level."""
        return tuple((s.row_choice, s.col_choice) for s in self.steps)

    @property
    def rows(self) -> tuple[int, ...]:
        """The deciding side's chosen strategy index per level."""
        return tuple(s.row for s in self.steps)

    @property
    def row_choices(self) -> tuple[str, ...]:
        """The deciding side's chosen strategy label per level."""
        return tuple(s.row_choice for s in self.steps)

    @property
    def labels(self) -> tuple[tuple[str, str], ...]:
        """Deprecated name of :attr:`choices`."""
        _renamed("Decision.labels", "Decision.choices")
        return self.choices

    @property
    def row_labels(self) -> tuple[str, ...]:
        """Deprecated name of :attr:`row_choices` (the chosen labels, not all of them)."""
        _renamed("Decision.row_labels", "Decision.row_choices")
        return self.row_choices

    @property
    def values(self) -> tuple[float, ...]:
        """Game value of each visited unit."""
        return tuple(float(s.value) for s in self.steps)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict; ``Decision.from_dict(d.to_dict())`` round-trips."""
        return {
            "rule": self.rule,
            "steps": [s.to_dict() for s in self.steps],
            "joint_probability": float(self.joint_probability),
            "map_probability": None
            if self.map_probability is None
            else float(self.map_probability),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Decision:
        """Inverse of :meth:`to_dict`; rejects unknown or missing keys."""
        _reject_unknown("Decision", data, _DECISION_KEYS)
        mp = data["map_probability"]
        return cls(
            rule=str(data["rule"]),
            steps=tuple(LevelStep.from_dict(s) for s in data["steps"]),
            joint_probability=float(data["joint_probability"]),
            map_probability=None if mp is None else float(mp),
        )

    def explain(self) -> str:
        """Readable multi-line account: each level's matrix, equilibrium and probabilities."""
        return explain_decision(self)

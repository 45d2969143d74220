"""Plain-text rendering of a :class:`~gutree.tree.decision.Decision`.

The text reads a decision through the two small protocols below (what it prints, nothing
more), so this module imports nothing of the tree: ``Decision.explain`` calls it, and no
import runs the other way.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np
import numpy.typing as npt

__all__ = ["explain_decision", "format_matrix"]

Floats = npt.NDArray[np.float64]


class LevelStep(Protocol):
    """What the text reads of a :class:`~gutree.tree.decision.LevelStep`."""

    @property
    def level(self) -> str: ...
    @property
    def unit(self) -> int: ...
    @property
    def row_labels(self) -> tuple[str, ...]: ...
    @property
    def col_labels(self) -> tuple[str, ...]: ...
    @property
    def row_choice(self) -> str: ...
    @property
    def col_choice(self) -> str: ...
    @property
    def payoff(self) -> Floats: ...
    @property
    def row_strategy(self) -> Floats: ...
    @property
    def col_strategy(self) -> Floats: ...
    @property
    def value(self) -> float: ...
    @property
    def is_pure(self) -> bool: ...
    @property
    def situation_probs(self) -> Floats: ...
    @property
    def max_marginals(self) -> Floats | None: ...
    @property
    def row_label(self) -> str: ...
    @property
    def col_label(self) -> str: ...
    @property
    def probability(self) -> float: ...


class Decision(Protocol):
    """What the text reads of a :class:`~gutree.tree.decision.Decision`."""

    @property
    def steps(self) -> Sequence[LevelStep]: ...
    @property
    def rule(self) -> str: ...
    @property
    def joint_probability(self) -> float: ...
    @property
    def map_probability(self) -> float | None: ...


_RULE_TEXT = {
    "map": "MAP: the most probable joint assignment (max-product variable elimination)",
    "greedy": "greedy (Algorithm 1): each side's most probable strategy at each level",
    "sample": "sample: each situation drawn from x_g * y_k",
}


def format_matrix(
    matrix: npt.NDArray[np.float64], row_labels: tuple[str, ...], col_labels: tuple[str, ...]
) -> list[str]:
    """Rows of a labelled matrix, aligned, values with 6 significant digits."""
    cells = [[f"{float(v) + 0.0:.6g}" for v in row] for row in np.asarray(matrix)]
    rw = max(len(s) for s in row_labels)
    cw = max([len(s) for s in col_labels] + [len(c) for r in cells for c in r])
    lines = [" " * rw + "  " + "  ".join(c.rjust(cw) for c in col_labels)]
    for lab, row in zip(row_labels, cells, strict=True):
        lines.append(lab.ljust(rw) + "  " + "  ".join(c.rjust(cw) for c in row))
    return lines


def _strategy(labels: tuple[str, ...], probs: npt.NDArray[np.float64]) -> str:
    return ", ".join(f"{lab} {float(p):.4g}" for lab, p in zip(labels, probs, strict=True))


def _step_lines(n: int, step: LevelStep) -> list[str]:
    kind = "pure" if step.is_pure else "mixed"
    out = [
        f"Level {n} '{step.level}' (unit {step.unit}): chose {step.row_choice!r} "
        f"against {step.col_choice!r}, P(situation | parent) = {step.probability:.6g}",
        "  payoff (rows: deciding side, maximiser; columns: adversary):",
    ]
    out += ["    " + s for s in format_matrix(step.payoff, step.row_labels, step.col_labels)]
    out.append(f"  equilibrium ({kind}), value {float(step.value) + 0.0:.6g}")
    out.append("    rows:    " + _strategy(step.row_labels, step.row_strategy))
    out.append("    columns: " + _strategy(step.col_labels, step.col_strategy))
    out.append("  situation probabilities x_g * y_k:")
    out += [
        "    " + s for s in format_matrix(step.situation_probs, step.row_labels, step.col_labels)
    ]
    if step.max_marginals is not None:
        out.append("  max-marginals (best complete path through each situation):")
        out += [
            "    " + s for s in format_matrix(step.max_marginals, step.row_labels, step.col_labels)
        ]
    return out


def explain_decision(decision: Decision) -> str:
    """Multi-line text explaining why the decision was taken; levels are numbered from 1,
    as in :meth:`gutree.tree.GUT.unit_paths` and the docs."""
    chosen = " / ".join(s.row_choice for s in decision.steps)
    lines = [
        f"GUT decision: {chosen}",
        f"rule: {_RULE_TEXT.get(decision.rule, decision.rule)}",
        f"joint probability of the chosen path: {decision.joint_probability:.6g}",
    ]
    if decision.map_probability is not None:
        lines.append(f"MAP probability (tau): {decision.map_probability:.6g}")
    for n, step in enumerate(decision.steps, start=1):
        lines += _step_lines(n, step)
    return "\n".join(lines)

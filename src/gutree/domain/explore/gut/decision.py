"""`ExploreDecision`: the Explore GUT's answer for one knowledge summary.

``formation`` (attack / defend / patrol), ``target_rule`` (nearest / lowest / highest),
``groups`` (1-3), the ranked targets ("group i engages the i-th target that the level-2
rule ranks"), the aliens' predicted strategies, the needs-hierarchy gating of each known
explorer, and the underlying tree :class:`~gutree.tree.Decision` for explanations.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from gutree.domain.explore.gut.features import TARGET_RULES, ExploreFeatures
from gutree.domain.explore.gut.models import check_decision_model, stopped_level
from gutree.domain.explore.gut.summary import KnowledgeSummary
from gutree.needs.config import NeedsConfig
from gutree.needs.hierarchy import LEVEL_NAMES, gate_formation, needs_levels
from gutree.tree import Decision

FORMATIONS = ("attack", "defend")
COORDINATION = ("independent", "dependent")
_KEYS = (
    "formation",
    "target_rule",
    "groups",
    "targets",
    "group_targets",
    "target_ids",
    "alien_formation",
    "alien_target_rule",
    "alien_coordination",
    "alien_strategies",
    "member_ids",
    "member_needs",
    "member_formations",
    "tree",
    "decision_model",
)
#: What :meth:`ExploreDecision.explain` says of each decision model.
_MODEL_TEXT = {
    "paper": "paper (explorers are the level-1 rows; the rule decides)",
    "authors-code": (
        "authors-code (level 1: floor(1000 W) with the aliens' modifiers on the rows, the "
        "row player's strategy read as the explorers'; 'nearest' ranked as 'lowest'; pure "
        "equilibria only, a mixed unit stops the descent at its first strategies; "
        "level 3: +H)"
    ),
}


@dataclass(frozen=True, eq=False)
class ExploreDecision:
    """What the explorers do, and what they predict the aliens do.

    Attributes
    ----------
    formation
        ``"attack"``, ``"defend"`` or ``"patrol"`` (no alien known).
    target_rule
        The level-2 rule (``"nearest"``, ``"lowest"``, ``"highest"``), None when patrolling.
    groups
        Number of groups (1, 2 or 3; 1 when patrolling).
    targets
        All known aliens, as indices into the summary's aliens, ranked by ``target_rule``.
    group_targets
        ``groups`` indices: group i engages the i-th ranked target (cycling if fewer).
    target_ids
        The ids of ``group_targets``.
    alien_formation, alien_target_rule, alien_coordination
        The aliens' chosen (most probable) strategies on the path; None when patrolling.
    alien_strategies
        The aliens' equilibrium mixed strategy at each visited unit, top level first.
    member_ids, member_needs, member_formations
        Per known explorer: id, needs level (``"met"``, ``"basic-unmet"``,
        ``"safety-unmet"``) and formation after gating (retreat / defend override).
    tree
        The tree decision (None when patrolling).
    decision_model
        The decision model that decided: ``"paper"`` or ``"authors-code"``
        (docs/explore-gut.md, "Decision models").
    """

    formation: str
    target_rule: str | None
    groups: int
    targets: tuple[int, ...]
    group_targets: tuple[int, ...]
    target_ids: tuple[int, ...]
    alien_formation: str | None
    alien_target_rule: str | None
    alien_coordination: str | None
    alien_strategies: tuple[tuple[float, ...], ...]
    member_ids: tuple[int, ...]
    member_needs: tuple[str, ...]
    member_formations: tuple[str, ...]
    tree: Decision | None
    decision_model: str = "paper"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict; :meth:`from_dict` round-trips it."""
        out: dict[str, Any] = {}
        for key in _KEYS:
            value = getattr(self, key)
            if key == "tree":
                value = None if value is None else value.to_dict()
            elif key == "alien_strategies":
                value = [list(v) for v in value]
            elif isinstance(value, tuple):
                value = list(value)
            out[key] = value
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> ExploreDecision:
        """Inverse of :meth:`to_dict`; unknown or missing keys raise ValueError
        (``decision_model`` may be missing: records written before it were ``"paper"``)."""
        unknown = sorted(set(data) - set(_KEYS))
        missing = [k for k in _KEYS if k not in data and k != "decision_model"]
        if unknown or missing:
            raise ValueError(f"ExploreDecision.from_dict: unknown {unknown}, missing {missing}")
        tree = data["tree"]
        return cls(
            formation=str(data["formation"]),
            target_rule=data["target_rule"],
            groups=int(data["groups"]),
            targets=tuple(int(v) for v in data["targets"]),
            group_targets=tuple(int(v) for v in data["group_targets"]),
            target_ids=tuple(int(v) for v in data["target_ids"]),
            alien_formation=data["alien_formation"],
            alien_target_rule=data["alien_target_rule"],
            alien_coordination=data["alien_coordination"],
            alien_strategies=tuple(tuple(float(x) for x in v) for v in data["alien_strategies"]),
            member_ids=tuple(int(v) for v in data["member_ids"]),
            member_needs=tuple(str(v) for v in data["member_needs"]),
            member_formations=tuple(str(v) for v in data["member_formations"]),
            tree=None if tree is None else Decision.from_dict(tree),
            decision_model=check_decision_model(
                data.get("decision_model", "paper"), "ExploreDecision.decision_model"
            ),
        )

    def summary_line(self) -> str:
        """One line: formation, rule, groups, targets."""
        if self.formation == "patrol":
            return "patrol, 1 group (no alien known)"
        return (
            f"{self.formation}, target {self.target_rule}, {self.groups} group(s), "
            f"targets {list(self.target_ids)}; aliens predicted: {self.alien_formation}, "
            f"{self.alien_target_rule}, {self.alien_coordination}"
        )

    def explain(self) -> str:
        """Readable text: the tree's explanation followed by the domain reading."""
        parts = [] if self.tree is None else [self.tree.explain()]
        parts.append("decision model: " + _MODEL_TEXT[self.decision_model])
        stop = None if self.tree is None else stopped_level(self.tree)
        if stop is not None and self.decision_model == "authors-code":
            parts.append(
                f"descent stopped at level {stop + 1} (mixed equilibrium): it and the "
                "levels below take their first strategies"
            )
        parts.append("decision: " + self.summary_line())
        gated = [
            f"explorer {i}: {need} -> {form}"
            for i, need, form in zip(
                self.member_ids, self.member_needs, self.member_formations, strict=True
            )
            if need != "met"
        ]
        if gated:
            parts.append("needs gating: " + "; ".join(gated))
        return "\n".join(parts)


def _members(summary: KnowledgeSummary, formation: str, levels: list[int]) -> dict[str, Any]:
    return {
        "member_ids": tuple(summary.explorers.ids.tolist()),
        "member_needs": tuple(LEVEL_NAMES[v] for v in levels),
        "member_formations": tuple(gate_formation(formation, v) for v in levels),
    }


def member_levels(summary: KnowledgeSummary, config: NeedsConfig) -> list[int]:
    """Needs level code of each known explorer (see :func:`gutree.needs.needs_levels`)."""
    return [int(v) for v in needs_levels(summary.explorers.hp, summary.explorers.energy, config)]


def patrol_decision(
    summary: KnowledgeSummary,
    config: NeedsConfig,
    levels: list[int] | None = None,
    decision_model: str = "paper",
) -> ExploreDecision:
    """Algorithm 1 with no alien known: Patrol, one group, no tree call."""
    levels = member_levels(summary, config) if levels is None else levels
    return ExploreDecision(
        formation="patrol",
        target_rule=None,
        groups=1,
        targets=(),
        group_targets=(),
        target_ids=(),
        alien_formation=None,
        alien_target_rule=None,
        alien_coordination=None,
        alien_strategies=(),
        tree=None,
        decision_model=decision_model,
        **_members(summary, "patrol", levels),
    )


def to_explore_decision(
    summary: KnowledgeSummary,
    tree: Decision,
    features: ExploreFeatures,
    index: int,
    config: NeedsConfig,
    levels: list[int] | None = None,
    decision_model: str = "paper",
) -> ExploreDecision:
    """Read a tree decision for ``summary`` (row ``index`` of ``features``).

    ``levels`` are the explorers' needs codes if already computed (else computed here);
    ``decision_model`` names the model that decided (the labels are read the same way:
    under ``"authors-code"`` the tree's rows are already the recorded explorers' choice).
    """
    levels = member_levels(summary, config) if levels is None else levels
    (f_row, f_col), (r_row, r_col), (g_row, g_col) = tree.path
    formation = FORMATIONS[f_row]
    ranking = features.alien_rank[index, r_row, : summary.m].tolist()
    groups = g_row + 1
    group_targets = tuple(ranking[i % summary.m] for i in range(groups))
    alien_ids = summary.aliens.ids.tolist()
    return ExploreDecision(
        formation=formation,
        target_rule=TARGET_RULES[r_row],
        groups=groups,
        targets=tuple(ranking),
        group_targets=group_targets,
        target_ids=tuple(alien_ids[i] for i in group_targets),
        alien_formation=FORMATIONS[f_col],
        alien_target_rule=TARGET_RULES[r_col],
        alien_coordination=COORDINATION[g_col],
        alien_strategies=tuple(tuple(np.asarray(s.col_strategy).tolist()) for s in tree.steps),
        tree=tree,
        decision_model=decision_model,
        **_members(summary, formation, levels),
    )

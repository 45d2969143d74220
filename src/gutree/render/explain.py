"""Each recorded decision explained, for the replay page (``docs/render.md``).

A traced trial records with each explorer decision what its deciders knew (one knowledge
summary a decider: :class:`~gutree.domain.explore.contract.DecisionKnowledge`). The page
shows, for a decision, those summaries and what ``gutree decide --json`` prints for them:
:func:`~gutree.domain.explore.gut.levels.decide_document`, the function that command
calls, so the page and the command give the same numbers.

A page holds at most :data:`EXPLAIN_BUDGET` agent rows of summaries (the explorers and
aliens of every explained summary, added up): a 1,000 v 1,000 trial decides about 1,500
times on summaries of some 1,500 agents each, which would make a page of hundreds of MB.
Over the budget, the decisions explained are spread evenly over the trial (every k-th,
the first included) and the others say that they were left out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from gutree.domain.explore.contract import DecisionKnowledge
from gutree.domain.explore.gut.levels import decide_document
from gutree.domain.explore.gut.summary import summaries_from_knowledge
from gutree.needs.config import NeedsConfig

#: Agent rows of knowledge summaries a page holds at most (module docstring): about
#: 19 MB of JSON before compression, 1.5 MB after at gzip level 6 (25v25 GUT (NC):
#: 43,000 rows).
EXPLAIN_BUDGET = 100_000


@dataclass(frozen=True)
class Explainer:
    """How a trial's explorer policy decided: what ``decide_document`` needs to decide
    again (``rule``, ``decision_model``, ``needs``), and the information model's name."""

    info: str
    rule: str = "map"
    decision_model: str = "paper"
    needs: NeedsConfig = field(default_factory=NeedsConfig)


def knowledge_rows(knowledge: DecisionKnowledge | None) -> int:
    """Agent rows of a decision's summaries (0 without knowledge)."""
    if knowledge is None:
        return 0
    return int(knowledge.explorer_ptr[-1] + knowledge.alien_ptr[-1])


def chosen(knowledge: Sequence[DecisionKnowledge | None], budget: int = EXPLAIN_BUDGET) -> set[int]:
    """Indices of the decisions to explain: every one with knowledge if their rows fit
    ``budget``, else every k-th of them (the first included) with k the smallest stride
    that fits."""
    present = [i for i, k in enumerate(knowledge) if k is not None]
    total = sum(knowledge_rows(knowledge[i]) for i in present)
    if total <= budget:
        return set(present)
    stride = max(2, math.ceil(total / max(budget, 1)))
    while stride <= len(present):
        picked = present[::stride]
        if sum(knowledge_rows(knowledge[i]) for i in picked) <= budget:
            return set(picked)
        stride += 1
    return set(present[:1])


def explain(knowledge: DecisionKnowledge, explainer: Explainer) -> dict[str, Any]:
    """One decision: ``{"summaries": [KnowledgeSummary.to_dict()], "decide": document}``,
    the document being ``gutree decide --json``'s for those summaries (which holds them
    too: the page's list is the document's, made once)."""
    summaries = summaries_from_knowledge(knowledge)
    e = explainer
    document = decide_document(summaries, e.needs, e.rule, None, e.decision_model)
    return {"summaries": document["summaries"], "decide": document}


def explain_all(
    knowledge: Sequence[DecisionKnowledge | None],
    explainer: Explainer,
    budget: int = EXPLAIN_BUDGET,
) -> list[dict[str, Any] | None]:
    """:func:`explain` for the decisions :func:`chosen` picks, None for the others."""
    picked = chosen(knowledge, budget)
    out: list[dict[str, Any] | None] = []
    for i, k in enumerate(knowledge):
        out.append(explain(k, explainer) if k is not None and i in picked else None)
    return out

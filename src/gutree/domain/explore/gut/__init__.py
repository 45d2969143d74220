"""The Explore GUT (paper, Tables 1-3): knowledge summaries, the per-state features of the
three levels (with their compiled kernel), the levels themselves, the decision record and
the decision landscape."""

from gutree.domain.explore.gut.decision import ExploreDecision
from gutree.domain.explore.gut.levels import build_explore_gut, decide_explore
from gutree.domain.explore.gut.summary import KnowledgeSummary

__all__ = ["ExploreDecision", "KnowledgeSummary", "build_explore_gut", "decide_explore"]

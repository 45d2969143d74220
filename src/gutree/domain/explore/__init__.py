"""The Explore domain: Explorers vs Aliens (paper, "Explore Domain Problem Statement").

Public API (see ``docs/explore-domain.md``): :class:`ExploreConfig`,
:class:`ExploreState`, :class:`Simulator`, :func:`run_trial`, :func:`trace_trial`,
:class:`TrialResult`, :class:`Trace`, the policy interfaces and the default policies.
"""

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.policy import (
    AlienOrders,
    AlienPolicy,
    AlienView,
    ExplorerOrders,
    ExplorerPolicy,
    ExplorerView,
    NearestExplorers,
    SelfInterestedAliens,
)
from gutree.domain.explore.result import TrialResult
from gutree.domain.explore.sim import Simulator, make_rng, run_trial, trace_trial
from gutree.domain.explore.state import (
    ADVANCE,
    ATTACK,
    CIRCLE,
    DEFEND,
    DEPENDENT,
    HOLD,
    INDEPENDENT,
    PATROL,
    RETREAT,
    ExploreState,
)
from gutree.domain.explore.trace import Trace

__all__ = [
    "ADVANCE",
    "ATTACK",
    "CIRCLE",
    "DEFEND",
    "DEPENDENT",
    "HOLD",
    "INDEPENDENT",
    "PATROL",
    "RETREAT",
    "AlienOrders",
    "AlienPolicy",
    "AlienView",
    "ExploreConfig",
    "ExploreState",
    "ExplorerOrders",
    "ExplorerPolicy",
    "ExplorerView",
    "NearestExplorers",
    "SelfInterestedAliens",
    "Simulator",
    "Trace",
    "TrialResult",
    "make_rng",
    "run_trial",
    "trace_trial",
]

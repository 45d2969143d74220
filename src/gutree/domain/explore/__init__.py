"""The Explore domain: Explorers vs Aliens (paper, "Explore Domain Problem Statement").

The house (``docs/architecture.md`` draws it):

- :mod:`config` - :class:`ExploreConfig`, shared by the simulator, the env, the renderer
  and the CLI; :mod:`codes` - formation / move / mode codes; :mod:`contract` - the views,
  the orders and the policy protocols; :mod:`targeting` - the targeting rules;
  :mod:`baselines` - the two simple policies;
- :mod:`sim` - the simulator (:class:`Simulator`, :func:`run_trial`, :func:`trace_trial`);
- :mod:`gut` - the Explore GUT (:func:`decide_explore`, :class:`KnowledgeSummary`);
- :mod:`env` - the PettingZoo env (:func:`parallel_env`), imported on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from gutree._lazy import lazy_names
from gutree.domain.explore.baselines import NearestExplorers, RushExplorers, SelfInterestedAliens
from gutree.domain.explore.codes import (
    ADVANCE,
    ATTACK,
    CIRCLE,
    DEFEND,
    DEPENDENT,
    HOLD,
    INDEPENDENT,
    PATROL,
    RETREAT,
)
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.contract import (
    AlienOrders,
    AlienPolicy,
    AlienView,
    ExplorerOrders,
    ExplorerPolicy,
    ExplorerView,
)
from gutree.domain.explore.sim import (
    ExploreState,
    Simulator,
    Trace,
    TrialResult,
    make_rng,
    run_trial,
    trace_trial,
)

if TYPE_CHECKING:
    from gutree.domain.explore.env import parallel_env
    from gutree.domain.explore.gut import KnowledgeSummary, decide_explore

#: The GUT and the env load on first use (the env pulls in PettingZoo).
__getattr__ = lazy_names(__name__, {
    "decide_explore": "gutree.domain.explore.gut",
    "KnowledgeSummary": "gutree.domain.explore.gut",
    "parallel_env": "gutree.domain.explore.env",
})  # fmt: skip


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
    "KnowledgeSummary",
    "NearestExplorers",
    "RushExplorers",
    "SelfInterestedAliens",
    "Simulator",
    "Trace",
    "TrialResult",
    "decide_explore",
    "make_rng",
    "parallel_env",
    "run_trial",
    "trace_trial",
]

"""The Explore simulator: state, parameters, world set-up, perception, the tick loop and
its rules (one phase a module under :mod:`rules`), traces and results.

The public entry points are :class:`Simulator`, :func:`run_trial` and :func:`trace_trial`.
"""

from gutree.domain.explore.sim.result import TrialResult
from gutree.domain.explore.sim.simulator import RngLike, Simulator, make_rng, run_trial, trace_trial
from gutree.domain.explore.sim.state import ExploreState
from gutree.domain.explore.sim.trace import Trace

__all__ = [
    "ExploreState",
    "RngLike",
    "Simulator",
    "Trace",
    "TrialResult",
    "make_rng",
    "run_trial",
    "trace_trial",
]

"""The Explore simulator: state, parameters, world set-up, perception, the tick loop and
its rules (one phase a module under :mod:`rules`), traces and results.

The public entry points are :class:`Simulator`, :func:`run_trial` and :func:`trace_trial`.
They load on first use: a config checks its start layout with the formation shapes and
the mountains of this package (``domain/explore/layout.py``), so importing one of those
must not import the simulator, which imports the config.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from gutree._lazy import lazy_names

if TYPE_CHECKING:
    from gutree.domain.explore.sim.result import TrialResult
    from gutree.domain.explore.sim.simulator import (
        RngLike,
        Simulator,
        make_rng,
        run_trial,
        trace_trial,
    )
    from gutree.domain.explore.sim.state import ExploreState
    from gutree.domain.explore.sim.trace import Trace

#: The public names load on first use (module docstring).
__getattr__ = lazy_names(__name__, {
    "ExploreState": "gutree.domain.explore.sim.state",
    "RngLike": "gutree.domain.explore.sim.simulator",
    "Simulator": "gutree.domain.explore.sim.simulator",
    "Trace": "gutree.domain.explore.sim.trace",
    "TrialResult": "gutree.domain.explore.sim.result",
    "make_rng": "gutree.domain.explore.sim.simulator",
    "run_trial": "gutree.domain.explore.sim.simulator",
    "trace_trial": "gutree.domain.explore.sim.simulator",
})  # fmt: skip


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

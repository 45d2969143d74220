"""Knowledge readings: what a decider counts as its n (explorers) and m (aliens).

The paper leaves open whose states GUT (NC) and QMIX-greedy count (GUT (NC): "computing
the winning rate based on its perceiving information"; QMIX: "based on the number of its
observing explorers and aliens"; GUT (PC): "the same situation as QMIX"). A *reading*
names one answer the text allows, as ``"<n>-<m>"``; ``docs/policies.md`` ("Knowledge
readings") lists them with the words each rests on, declared before explore_v2's fit,
which picks one per policy. A world declares its readings (``ExploreConfig.nc_reading``
for GUT (NC), ``ExploreConfig.local_reading`` for QMIX-greedy and GUT (PC)); explore_v0
and explore_v1 keep the readings they were built with (the first of each list).

n (whose states a decider's W counts):

- ``neighbours``: itself and the explorers it perceives (within its sensing range);
- ``self``: itself alone.

m (which aliens it counts):

- ``perceived`` (GUT (NC)), ``own`` (QMIX, GUT (PC)): the living aliens it perceives itself;
- ``shared`` (QMIX, GUT (PC)): the living aliens it or any explorer it observes perceives
  (it shares information with the explorers it observes);
- ``engaging``: the living aliens it perceives whose target it is.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.config import EVENTS, LOCAL_READINGS, NC_READINGS
from gutree.domain.explore.contract import ExplorerView
from gutree.policies.communication import Lists
from gutree.policies.knowledge import local_aliens, own_rows

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]


def parts(reading: str) -> tuple[str, str]:
    """``(n, m)`` of a reading (``"self-own"`` -> ``("self", "own")``)."""
    n, _, m = reading.partition("-")
    return n, m


def known_aliens(view: ExplorerView, local: Lists, m: str) -> BoolArray:
    """``(n_e, n_a)``: the living aliens each explorer counts under the m reading ``m``
    (``local``: each explorer's closed observation lists, for ``shared``)."""
    if m == "shared":
        return local_aliens(view, local)
    own: BoolArray = (
        np.asarray(view.perceived, dtype=bool) & np.asarray(view.alien_alive, dtype=bool)[None, :]
    )
    if m == "engaging":
        mine = np.asarray(view.alien_target)[None, :] == np.arange(view.n_explorers)[:, None]
        out: BoolArray = own & mine
        return out
    return own


def member_rows(local: Lists, n: str, deciders: IntArray, n_explorers: int) -> Lists:
    """The rows of explorers each decider counts under the n reading ``n``."""
    if n == "self":
        return own_rows(deciders, n_explorers)
    return local.take(deciders)


__all__ = ["EVENTS", "LOCAL_READINGS", "NC_READINGS", "known_aliens", "member_rows", "parts"]

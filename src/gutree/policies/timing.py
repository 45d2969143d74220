"""When an explorer decides: at every team event, or at the events of its own knowledge.

Algorithm 1 decides "while there is at least one new alien" (``Delta |beta| >= 1``), a
target died or the needs changed; the simulator raises a decision event whenever any of
these happens to any explorer (the team's shared perception: docs/explore-domain.md,
"One tick"). A policy whose explorers share everything (GUT (FC)) decides at every such
event. A policy that does not communicate (GUT (NC)), or only with the explorers it
observes (QMIX-greedy, GUT (PC)), cannot know of an event outside its knowledge; under the
``own`` reading of its world (``ExploreConfig.nc_events``, ``ExploreConfig.local_events``;
docs/policies.md, "Knowledge readings") an explorer decides only when its own knowledge
shows one:

- its first decision with an alien known;
- an alien in its knowledge that was not in it at its last decision (a new alien);
- its target died;
- its needs level changed (safety or basic need met / unmet);
- its retreat is over.

The others keep the orders in force (given again, not counted as decisions:
``ExplorerOrders.decided``). ``team`` (explore_v0's and explore_v1's reading): every living
explorer decides at every event.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, ClassVar

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.codes import RETREAT
from gutree.domain.explore.config import EVENTS, LOCAL_READINGS
from gutree.domain.explore.contract import ExplorerView
from gutree.needs.config import NeedsConfig
from gutree.needs.hierarchy import MET, needs_levels
from gutree.policies.base import PolicyBase
from gutree.policies.readings import known_aliens, parts

if TYPE_CHECKING:
    from gutree.domain.explore.config import ExploreConfig
    from gutree.policies.communication import Lists
    from gutree.policies.orders import OrderBuilder

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]


@dataclass
class OwnEvents:
    """Per explorer, what it knew at its last decision (reset for each trial)."""

    known: BoolArray = field(default_factory=lambda: np.zeros((0, 0), dtype=np.bool_))
    level: IntArray = field(default_factory=lambda: np.full(0, MET, dtype=np.int64))
    decided_once: BoolArray = field(default_factory=lambda: np.zeros(0, dtype=np.bool_))

    def reset(self, n_explorers: int, n_aliens: int) -> None:
        """Nothing known yet: every explorer's first decision is an event."""
        self.known = np.zeros((n_explorers, n_aliens), dtype=np.bool_)
        self.level = np.full(n_explorers, MET, dtype=np.int64)
        self.decided_once = np.zeros(n_explorers, dtype=np.bool_)

    def changed(self, view: ExplorerView, known: BoolArray, needs: NeedsConfig) -> BoolArray:
        """The living explorers whose own knowledge shows an event (module docstring); they
        are remembered as having decided now."""
        if self.known.shape != known.shape:
            self.reset(*known.shape)
        alive = np.asarray(view.alive, dtype=bool)
        target = np.asarray(view.target, dtype=np.int64)
        alien_alive = np.asarray(view.alien_alive, dtype=bool)
        level = needs_levels(view.hp, view.energy, needs).astype(np.int64)
        target_died = (target >= 0) & ~alien_alive[np.maximum(target, 0)]
        new_alien = (known & ~self.known).any(axis=1)
        over = np.asarray(view.move) == RETREAT
        if view.retreating is not None:
            over &= ~np.asarray(view.retreating, dtype=bool)
        first = ~self.decided_once & known.any(axis=1)
        out: BoolArray = alive & (first | new_alien | target_died | (level != self.level) | over)
        self.known[out] = known[out]
        self.level[out] = level[out]
        self.decided_once |= out & known.any(axis=1)
        return out


def deciding(
    events: str, memory: OwnEvents, view: ExplorerView, known: BoolArray, needs: NeedsConfig
) -> BoolArray | None:
    """Who decides now: ``None`` (``team``: every living explorer), or the mask of the
    explorers whose own knowledge shows an event (``own``)."""
    if events == "team":
        return None
    return memory.changed(view, known, needs)


@dataclass
class ReadingPolicy(PolicyBase):
    """A policy whose knowledge reading and timing are its world's: the fields named by
    :attr:`READS` (reading, events) are read from the config at every ``reset``."""

    #: the ``ExploreConfig`` fields of the reading and of the events (GUT (NC)'s, or
    #: QMIX-greedy's and GUT (PC)'s), and their values before the first ``reset``
    READS: ClassVar[tuple[str, str]] = ("local_reading", "local_events")
    FIRST: ClassVar[tuple[str, str]] = (LOCAL_READINGS[0], EVENTS[0])

    reading: str = field(default="", init=False)
    events: str = field(default="", init=False)
    memory: OwnEvents = field(default_factory=OwnEvents, init=False, repr=False)

    def __post_init__(self) -> None:
        super().__post_init__()
        self.reading, self.events = self.FIRST

    def who_decides(
        self, view: ExplorerView, local: Lists, out: OrderBuilder
    ) -> tuple[BoolArray, BoolArray | None, IntArray]:
        """``(known, decided, deciders)``: the aliens each explorer counts under the
        reading (``local``: who it observes), who decides now (None: every living
        explorer) and, of those, the ones that know an alien; an explorer that does not
        decide now keeps its orders (``out.keep``)."""
        alive = np.asarray(view.alive, dtype=bool)
        known = known_aliens(view, local, parts(self.reading)[1])
        decided = deciding(self.events, self.memory, view, known, self.needs_config)
        now = alive if decided is None else decided
        if decided is not None:
            out.keep(alive & ~decided)
        return known, decided, np.flatnonzero(now & known.any(axis=1))

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Reset the information model; take the world's knowledge reading and timing."""
        super().reset(config, rng)
        reading, events = self.READS
        self.reading, self.events = getattr(config, reading), getattr(config, events)
        self.memory.reset(config.n_explorers, config.n_aliens)


__all__ = ["OwnEvents", "ReadingPolicy", "deciding"]

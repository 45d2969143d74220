"""The contract between the Explore simulator and the policies: views, orders, protocols.

The simulator calls a side's policy only when Algorithm 1 says so (explorers: at least
one new alien perceived, a current target died, a retreat is over, contact is regained,
or the optional re-decision period; aliens: an alien without a valid target perceives an
explorer, or its target died or left its sensing range). It hands the policy a frozen
*view* of what that side can know and receives *orders*. Arrays in views are read-only
copies; orders are validated (:meth:`ExplorerOrders.validate`) before they take effect.
Explorer indices are ``0 .. n_e - 1`` and alien indices ``0 .. n_a - 1`` (local to their
side) everywhere in this module.

**An explorer policy** (:class:`ExplorerPolicy`) must have:

- ``name`` (compulsory): the registry name, written into every record (``policy``);
- ``reset(config, rng)`` (compulsory): called once per trial, before the first decision,
  with the trial's :class:`~gutree.domain.explore.config.ExploreConfig` and its only
  Generator; per-trial state (e.g. a learned predictor) is cleared here;
- ``decide(view, rng) -> ExplorerOrders`` (compulsory): orders for *every* explorer
  (orders of dead explorers are ignored). Randomness comes only from ``rng``.

Optional, per order: ``comm_rounds`` (0 = no communication, no energy charged),
``move`` (ADVANCE by default), ``group`` (0). Optional attribute ``needs_watch``: a pair
``(hp, energy)``; an explorer whose HP (energy) falls below it is a decision event at the
next tick (a policy that gates on the needs hierarchy declares its thresholds so).
Optional method ``last_knowledge() -> DecisionKnowledge | None``: what the deciders of
the last ``decide`` knew (:class:`DecisionKnowledge`, ``None`` when nobody decided on a
knowledge summary); a traced trial records it with each decision, so that a replay can
explain the decision (``gutree.render.page``). To be usable by name, declare a factory as
an entry point of your package (group ``gutree.explorer_policies``;
``docs/extending.md``) or register it in one process
(``gutree.policies.register_explorer_policy``); it is called with ``info=`` and
``needs_config=`` (accept and ignore them if unused); check it with
``gutree.policies.check_explorer_policy``. An alien policy (:class:`AlienPolicy`) is the
same with :class:`AlienView` and :class:`AlienOrders`.

Example, a team that engages the first perceived alien (a complete policy)::

    import numpy as np
    from gutree.domain.explore.codes import ATTACK
    from gutree.domain.explore.contract import ExplorerOrders

    class FirstSeen:
        name = "first-seen"

        def reset(self, config, rng):
            pass

        def decide(self, view, rng):
            orders = ExplorerOrders.patrol(view.n_explorers)   # everyone patrols
            seen = np.flatnonzero(view.alien_alive)
            if seen.size:
                orders.formation[view.alive] = ATTACK
                orders.target[view.alive] = seen[0]
            return orders

``docs/extending.md`` adds it to the registry and tests it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Protocol, TypeVar, runtime_checkable

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import (
    BoolArray,
    FloatArray,
    IntArray,
)

if TYPE_CHECKING:
    from gutree.domain.explore.config import ExploreConfig


@compiled
def _components(indptr, indices, alive):  # type: ignore[no-untyped-def]
    """Component labels of a CSR graph over the living agents (see
    :meth:`Adjacency.components`)."""
    n = alive.shape[0]
    label = np.full(n, -1, dtype=np.int64)
    stack = np.empty(max(n, 1), dtype=np.int64)
    n_comp = 0
    for s in range(n):
        if not alive[s] or label[s] >= 0:
            continue
        label[s] = n_comp
        top = 0
        stack[0] = s
        while top >= 0:
            v = stack[top]
            top -= 1
            for q in range(indptr[v], indptr[v + 1]):
                k = indices[q]
                if alive[k] and label[k] < 0:
                    label[k] = n_comp
                    top += 1
                    stack[top] = k
        n_comp += 1
    return label


@dataclass(frozen=True)
class Adjacency:
    """A graph over ``n`` agents as CSR arrays (an adjacency list, no ``n x n`` matrix):
    the neighbours of agent ``i`` are ``indices[indptr[i]:indptr[i + 1]]``, ascending.

    The views' proximity graphs come in this form (built from a uniform grid,
    ``gutree.domain.explore.sim.grid``); :meth:`dense` gives the ``(n, n)`` bool matrix
    for consumers that want one (it costs ``n**2`` bytes: fine for small teams).
    """

    indptr: IntArray
    indices: IntArray

    @property
    def n(self) -> int:
        """Number of agents (nodes)."""
        return int(self.indptr.shape[0]) - 1

    def neighbours(self, i: int) -> IntArray:
        """The neighbours of agent ``i``, ascending."""
        out: IntArray = self.indices[self.indptr[i] : self.indptr[i + 1]]
        return out

    def degrees(self) -> IntArray:
        """``(n,)``: the number of neighbours of each agent."""
        out: IntArray = np.diff(self.indptr)
        return out

    def components(self, alive: BoolArray) -> IntArray:
        """Connected component of each living agent (through living agents): labels 0,
        1, ... in order of the lowest member index; -1 for the dead."""
        out: IntArray = _components(self.indptr, self.indices, np.asarray(alive, np.bool_))
        return out

    def dense(self) -> BoolArray:
        """The ``(n, n)`` bool adjacency matrix (read-only)."""
        out = np.zeros((self.n, self.n), dtype=np.bool_)
        out[np.repeat(np.arange(self.n), self.degrees()), self.indices] = True
        out.setflags(write=False)
        return out

    @classmethod
    def from_dense(cls, matrix: BoolArray) -> Adjacency:
        """The CSR form of an ``(n, n)`` bool matrix (e.g. a view built by hand)."""
        m = np.asarray(matrix, dtype=np.bool_)
        rows, cols = np.nonzero(m)
        indptr = np.zeros(m.shape[0] + 1, dtype=np.int64)
        np.cumsum(np.bincount(rows, minlength=m.shape[0]), out=indptr[1:])
        return cls(indptr, cols.astype(np.int64))


@dataclass(frozen=True)
class SideView:
    """The fields every view has: the tick and the side's own state (``positions`` (n,
    2); ``hp``, ``energy``, ``unit_attack_cost`` (energy per attack), ``attack_ability``
    ``t = gamma * e`` (n,); ``alive`` (n,) bool), n being the side's agents."""

    tick: int
    positions: FloatArray
    hp: FloatArray
    energy: FloatArray
    alive: BoolArray
    unit_attack_cost: FloatArray
    attack_ability: FloatArray


@dataclass(frozen=True)
class ExplorerView(SideView):
    """What the explorers can know when they decide (ground truth; information models
    in ``gutree.policies`` decide what a policy may use).

    Attributes
    ----------
    tick : int
        Current tick.
    positions : (n_e, 2); hp, energy, unit_attack_cost, attack_ability,
    defence_ability : (n_e,); alive : (n_e,) bool
        The explorers' own state (``unit_attack_cost`` = energy per attack;
        abilities ``t = gamma * e``, ``r = delta * e``).
    formation, group, target, move : (n_e,) int
        The orders in force (target = alien index or -1).
    perceived : (n_e, n_a) bool
        ``perceived[i, j]``: living alien j is within explorer i's sensing range.
    alien_perceived : (n_a,) bool
        ``perceived.any(axis=0)``: perceived by at least one explorer (shared perception).
    alien_positions : (n_a, 2); alien_hp, alien_energy, alien_unit_attack_cost,
    alien_attack_ability, alien_defence_ability : (n_a,)
        Truth for perceived aliens, 0 for the others.
    alien_alive : (n_a,) bool
        True for perceived living aliens (False = dead or not perceived).
    new_aliens : (n_a,) bool
        Aliens perceived for the first time since the previous decision.
    died : (n_a,) bool
        Aliens that died since the previous decision.
    hp_uc : (n_e, n_a)
        HP lost by explorer i on the last hit received from alien j (0 = never hit):
        the indirect observable HP_uc of the paper's Information Prediction section.
    hp_asc : float
        Mean HP lost per explorer so far (HP_asc).
    observation_graph : Adjacency
        Living explorers within sensing range of each other (no self loops), as CSR
        arrays; ``observation`` is the same graph as an ``(n_e, n_e)`` bool matrix
        (built on first use).
    communication_graph : Adjacency
        Living explorers within communication range of each other (no self loops);
        ``communication`` the same as an ``(n_e, n_e)`` bool matrix (built on first use).
    treasure : (2,)
        Treasure position.
    alien_target, alien_mode : (n_a,) int or None
        Truth for perceived aliens: the explorer each one attacks (-1 none) and its mode
        (INDEPENDENT / DEPENDENT); -1 / 0 for the others. Optional (``None`` when a view
        is built by hand); the simulator always fills them.
    retreating : (n_e,) bool or None
        Explorers whose retreat is not over: their move is RETREAT and they have perceived
        a living alien within the last ``retreat_clear_ticks`` ticks (the sensing range's
        crossing time; the retreat ends when that many ticks pass without one). The
        policies' needs gating holds their retreat through other explorers' decision
        events (:class:`gutree.policies.orders.OrderBuilder`). ``None`` (a view built
        by hand): nobody is mid-retreat. The simulator always fills it.
    """

    defence_ability: FloatArray
    formation: IntArray
    group: IntArray
    target: IntArray
    move: IntArray
    perceived: BoolArray
    alien_perceived: BoolArray
    alien_positions: FloatArray
    alien_hp: FloatArray
    alien_energy: FloatArray
    alien_alive: BoolArray
    alien_unit_attack_cost: FloatArray
    alien_attack_ability: FloatArray
    alien_defence_ability: FloatArray
    new_aliens: BoolArray
    died: BoolArray
    hp_uc: FloatArray
    hp_asc: float
    observation_graph: Adjacency
    communication_graph: Adjacency
    treasure: FloatArray
    alien_target: IntArray | None = None
    alien_mode: IntArray | None = None
    retreating: BoolArray | None = None

    @property
    def n_explorers(self) -> int:
        """Number of explorers (living or dead)."""
        return int(self.hp.shape[0])

    @property
    def n_aliens(self) -> int:
        """Number of aliens (living or dead): one entry each in ``alien_hp``."""
        return len(self.alien_hp)

    @cached_property
    def observation(self) -> BoolArray:
        """``observation_graph`` as an ``(n_e, n_e)`` bool matrix (built once)."""
        return self.observation_graph.dense()

    @cached_property
    def communication(self) -> BoolArray:
        """``communication_graph`` as an ``(n_e, n_e)`` bool matrix (built once)."""
        return self.communication_graph.dense()


_ORDER_FIELDS = ("formation", "target", "group", "comm_rounds", "move")
_MAX_ROUNDS = 1_000_000


def _order_limits(n_aliens: int) -> tuple[tuple[int, int], ...]:
    return ((0, 2), (-1, n_aliens - 1), (0, 2), (0, _MAX_ROUNDS), (0, 2))


@compiled
def _orders_in_range(formation, target, group, comm, move, n_aliens):  # type: ignore[no-untyped-def]
    """Every order value in range (the fast path of :meth:`ExplorerOrders.validate`)."""
    for i in range(formation.shape[0]):
        if formation[i] < 0 or formation[i] > 2 or group[i] < 0 or group[i] > 2:
            return False
        if target[i] < -1 or target[i] >= n_aliens or move[i] < 0 or move[i] > 2:
            return False
        if comm[i] < 0 or comm[i] > _MAX_ROUNDS:
            return False
    return True


@dataclass(frozen=True)
class ExplorerOrders:
    """Orders for every explorer (orders of dead explorers are ignored).

    Attributes
    ----------
    formation : (n_e,) int
        PATROL (0), ATTACK (1) or DEFEND (2).
    target : (n_e,) int
        Alien index to engage, or -1 (advance to the treasure).
    group : (n_e,) int
        Group 0, 1 or 2. Formations are laid out per formation unit: living ADVANCE
        explorers with the same group and target, connected in the observation graph
        (:func:`gutree.domain.explore.sim.rules.units.formation_units`).
    comm_rounds : (n_e,) int
        Communication rounds this explorer spends on this decision (energy charged
        ``communication_cost`` each).
    move : (n_e,) int
        ADVANCE (0; engage the target, else head for the treasure), RETREAT (1; back
        towards the start, no attack) or HOLD (2; stay, attack in range).
    decided : (n_e,) bool or None
        Optional: which explorers made a decision now (the others' orders are the ones in
        force, given again). ``None`` (the default) means every explorer decided. Only the
        decision counts of the result read it (``attack_orders``, ``defend_orders``: the
        orders a trial gives, as the authors' records count them).
    """

    formation: IntArray
    target: IntArray
    group: IntArray
    comm_rounds: IntArray
    move: IntArray
    decided: BoolArray | None = None

    def validate(self, n_explorers: int, n_aliens: int) -> None:
        """Raise ValueError naming the field if a shape or a value is out of range.

        One vectorised check (the five arrays stacked, one min and one max per row); only
        when it fails are the fields checked one by one for the message.
        """
        if self.decided is not None:
            d = self.decided
            if type(d) is not np.ndarray or d.dtype != np.bool_ or d.shape != (n_explorers,):
                raise ValueError(f"ExplorerOrders.decided: must be None or a bool array of "
                                 f"shape ({n_explorers},)")  # fmt: skip
        arrays = (self.formation, self.target, self.group, self.comm_rounds, self.move)
        if all(
            type(a) is np.ndarray and a.shape == (n_explorers,) and a.dtype == np.int64
            for a in arrays
        ) and _orders_in_range(*arrays, n_aliens):
            return
        for name, (low, high) in zip(_ORDER_FIELDS, _order_limits(n_aliens), strict=True):
            _check_int_array(f"ExplorerOrders.{name}", getattr(self, name), n_explorers,
                             low, high)  # fmt: skip

    @classmethod
    def patrol(cls, n_explorers: int) -> ExplorerOrders:
        """Everyone in one group, Patrol formation, no target, no communication."""
        zeros = np.zeros(n_explorers, dtype=np.int64)
        return cls(zeros.copy(), np.full(n_explorers, -1, dtype=np.int64), zeros.copy(),
                   zeros.copy(), zeros.copy())  # fmt: skip


@dataclass(frozen=True)
class AlienView(SideView):
    """What the aliens can know (each alien its own perception; they do not communicate).

    Attributes
    ----------
    tick : int
    positions : (n_a, 2); hp, energy, unit_attack_cost, attack_ability : (n_a,);
    alive : (n_a,) bool
        The aliens' own state.
    target, mode : (n_a,) int
        Orders in force (target = explorer index or -1).
    perceived : (n_a, n_e) bool
        Living explorer i within alien j's sensing range.
    explorer_positions : (n_e, 2); explorer_hp, explorer_energy,
    explorer_attack_ability : (n_e,); explorer_alive : (n_e,) bool
        Truth (an alien may only use the rows it perceives).
    neighbour_graph : Adjacency
        Living aliens within each other's sensing range (for Dependent aliens), as CSR
        arrays; ``neighbours`` the same as an ``(n_a, n_a)`` bool matrix (built on
        first use).
    needs_target : (n_a,) bool
        Living aliens whose target is missing, dead or out of their sensing range.
    """

    target: IntArray
    mode: IntArray
    perceived: BoolArray
    explorer_positions: FloatArray
    explorer_hp: FloatArray
    explorer_energy: FloatArray
    explorer_attack_ability: FloatArray
    explorer_alive: BoolArray
    neighbour_graph: Adjacency
    needs_target: BoolArray

    @cached_property
    def neighbours(self) -> BoolArray:
        """``neighbour_graph`` as an ``(n_a, n_a)`` bool matrix (built once)."""
        return self.neighbour_graph.dense()


@dataclass(frozen=True)
class AlienOrders:
    """Orders for every alien: ``target`` (explorer index or -1) and ``mode``
    (INDEPENDENT 0 / DEPENDENT 1, recorded for the statistics)."""

    target: IntArray
    mode: IntArray

    def validate(self, n_aliens: int, n_explorers: int) -> None:
        """Raise ValueError naming the field if a shape or a value is out of range."""
        _check_int_array("AlienOrders.target", self.target, n_aliens, -1, n_explorers - 1)
        _check_int_array("AlienOrders.mode", self.mode, n_aliens, 0, 1)


@dataclass(frozen=True)
class DecisionKnowledge:
    """What the deciders of one explorer decision knew: one knowledge summary a decider
    (``gutree.domain.explore.gut.KnowledgeSummary``), as flat arrays.

    Attributes
    ----------
    self_id : (B,) int
        The deciding explorer of each summary, or -1 (a cluster or the team decides).
    explorer_ptr : (B + 1,) int
        Summary b knows the explorers ``explorer_ptr[b]:explorer_ptr[b + 1]`` of
        ``explorer_id`` / ``explorer_state``.
    explorer_id : (K,) int; explorer_state : (K, 5) float
        Their indices and ``x, y, hp, energy, attack_cost`` as the summary holds them.
    alien_ptr : (B + 1,) int; alien_id : (M,) int; alien_state : (M, 5) float
        The same for the known aliens, energy and attack cost as the information model
        estimated them.
    """

    self_id: IntArray
    explorer_ptr: IntArray
    explorer_id: IntArray
    explorer_state: FloatArray
    alien_ptr: IntArray
    alien_id: IntArray
    alien_state: FloatArray

    @property
    def n_summaries(self) -> int:
        """B, the number of deciders."""
        return int(self.self_id.shape[0])


ViewT = TypeVar("ViewT", contravariant=True)
OrdersT = TypeVar("OrdersT", covariant=True)


@runtime_checkable
class Policy(Protocol[ViewT, OrdersT]):
    """A side's decision maker: ``name``, ``reset`` and ``decide`` (module docstring)."""

    @property
    def name(self) -> str:
        """Registry name, e.g. ``"gut-fc"`` or ``"self"``."""

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Prepare for a new trial (called once before the first decision)."""

    def decide(self, view: ViewT, rng: np.random.Generator) -> OrdersT:
        """Return orders for every agent of the side given ``view``."""


@runtime_checkable
class ExplorerPolicy(Policy[ExplorerView, ExplorerOrders], Protocol):
    """The explorers' decision maker (GUT (NC/PC/FC), QMIX-greedy, the baselines, ...)."""


@runtime_checkable
class AlienPolicy(Policy[AlienView, AlienOrders], Protocol):
    """The aliens' decision maker (self-interested, QMIX-style, ...)."""


def _check_int_array(name: str, arr: object, n: int, low: int, high: int) -> None:
    if not isinstance(arr, np.ndarray) or arr.shape != (n,):
        shape = getattr(arr, "shape", None)
        raise ValueError(f"{name}: must be an integer array of shape ({n},), got {shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        raise ValueError(f"{name}: must have an integer dtype, got {arr.dtype}")
    if n and (int(arr.min()) < low or int(arr.max()) > high):
        raise ValueError(
            f"{name}: values must be in [{low}, {high}], got [{arr.min()}, {arr.max()}]"
        )


__all__ = [
    "Adjacency",
    "AlienOrders",
    "AlienPolicy",
    "AlienView",
    "DecisionKnowledge",
    "ExplorerOrders",
    "ExplorerPolicy",
    "ExplorerView",
]

"""`Simulator` and `run_trial`: one Explore trial, deterministic from its seed.

The compiled loop (:mod:`.loop`) runs ticks until a side must decide (Algorithm 1's
triggers) or the trial ends; only then does Python build a view and call the policy. The
baselines ``nearest`` (one group) and ``self`` are decided inside the loop itself, the
same decisions bit for bit (:mod:`..baselines_kernel`; ``baselines.loop_plan`` says when).
A simulator holds nothing but numpy arrays, a Generator and the policies, so it pickles
mid-run and resumes with the same trajectory.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from gutree.domain.explore import baselines, contract
from gutree.domain.explore.baselines_kernel import (
    P_A_ON,
    P_E_ON,
    draw_ahead,
    draws_ahead_possible,
    give_back,
)
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.sim.loop import run_state
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.params import (
    EV_ALIEN,
    EV_DONE,
    EV_EXPLORER,
    pack_params,
    watch_needs,
)
from gutree.domain.explore.sim.perception import alien_view, explorer_view
from gutree.domain.explore.sim.result import TrialResult
from gutree.domain.explore.sim.rules.bodies import contact_scratch
from gutree.domain.explore.sim.rules.units import (
    charge_communication,
    formation_units,
    put_alien_orders,
    put_explorer_orders,
)
from gutree.domain.explore.sim.state import (
    C_A_ATTACKS,
    C_A_DECISIONS,
    C_A_ENERGY,
    C_A_EVENT,
    C_A_HP,
    C_A_MOVES,
    C_ATTACK_ORDERS,
    C_COMM,
    C_DECISIONS,
    C_DEFEND_ORDERS,
    C_DISENGAGE_TICK,
    C_DISENGAGED,
    C_DONE,
    C_E_ATTACKS,
    C_E_ENERGY,
    C_E_EVENT,
    C_E_HP,
    C_E_MOVES,
    C_TIMED_OUT,
    C_WON,
    ExploreState,
)
from gutree.domain.explore.sim.trace import Trace, TraceRecorder
from gutree.domain.explore.sim.world import initial_state

RngLike = int | np.random.SeedSequence | np.random.Generator
#: Draws lent to the tick loop at first, per alien, when it decides for the aliens (one
#: a needing alien a decision: a 25v25 nearest-vs-self trial takes a few hundred); at
#: most 4,096 plus one per alien, doubled after they fell short (the trial is the same
#: whatever the number: a decision they do not cover is made in Python).
FIRST_DRAWS_AHEAD = 32


def make_rng(rng_or_seed: RngLike) -> np.random.Generator:
    """One Generator per trial: from an int or SeedSequence, or the Generator itself."""
    if isinstance(rng_or_seed, np.random.Generator):
        return rng_or_seed
    if isinstance(rng_or_seed, np.random.SeedSequence):
        return np.random.default_rng(rng_or_seed)
    if isinstance(rng_or_seed, bool) or not isinstance(rng_or_seed, int | np.integer):
        raise ValueError(f"rng_or_seed: must be an int, SeedSequence or Generator, "
                         f"got {type(rng_or_seed).__name__}")  # fmt: skip
    if rng_or_seed < 0:
        raise ValueError(f"rng_or_seed: must be >= 0, got {rng_or_seed}")
    return np.random.default_rng(np.random.SeedSequence(int(rng_or_seed)))


class Simulator:
    """One trial of the Explore domain.

    Parameters
    ----------
    config
        The trial's constants.
    explorer_policy, alien_policy
        Decision makers; ``None`` means orders come from outside
        (:meth:`apply_explorer_orders` / :meth:`apply_alien_orders`, e.g. the PettingZoo
        env) and a pending event only sets :attr:`needs_explorer_decision` /
        :attr:`needs_alien_decision`.
    rng_or_seed
        The trial's randomness (an int seed, a SeedSequence or a Generator).
    trace_every
        Record a trace frame every ``k`` ticks (0 = no trace; ``None`` = the config's
        ``trace_every``).
    """

    def __init__(
        self,
        config: ExploreConfig,
        explorer_policy: contract.ExplorerPolicy | None,
        alien_policy: contract.AlienPolicy | None,
        rng_or_seed: RngLike,
        trace_every: int | None = None,
    ) -> None:
        self.config = config
        self._rng = make_rng(rng_or_seed)
        # the aliens' draws lent to the tick loop (taken ahead from the Generator, given
        # back unused when Python needs it: the rng property); none lent yet
        self._half: tuple[int, int] | None = None
        self._draws = np.zeros(0)
        self._drawn = np.zeros(1, dtype=np.int64)
        self.state: ExploreState = initial_state(config, self.rng)
        self.explorer_policy = explorer_policy
        self.alien_policy = alien_policy
        self._params = pack_params(config)
        if config.needs_events:
            watch_needs(self._params, getattr(explorer_policy, "needs_watch", None))
        self._polys_e = mountain_polygons(config, config.explorer_body_radius)
        self._polys_a = mountain_polygons(config, config.alien_body_radius)
        #: the aliens' posts: where each stands at the start (guarding aliens return there)
        self._post = self.state.pos[config.n_explorers :].copy()
        #: the bodies' contact lists, kept from one run of ticks to the next (loop.run_state)
        self._contacts = list(contact_scratch(config.n_agents))
        self._skip_sense = False
        self._plan = np.zeros(0)  # (set below: the sides the tick loop decides itself)
        self._stop = EV_EXPLORER | EV_ALIEN
        self.needs_explorer_decision = False
        self.needs_alien_decision = False
        every = config.trace_every if trace_every is None else trace_every
        if every < 0:
            raise ValueError(f"trace_every: must be >= 0, got {every}")
        self._trace = TraceRecorder(every) if every > 0 else None
        if explorer_policy is not None:
            explorer_policy.reset(config, self.rng)
        if alien_policy is not None:
            alien_policy.reset(config, self.rng)
        if self._trace is not None:
            self._trace.frame(self.state)
        #: the aliens' draws lent to the loop at once (doubled when they fell short)
        self._ahead = min(FIRST_DRAWS_AHEAD * config.n_aliens, 4096) + config.n_aliens
        self._planned: tuple[Any, Any] = (None, None)
        self._replan()

    # ----------------------------------------------------------------- properties
    @property
    def rng(self) -> np.random.Generator:
        """The trial's Generator, where the draws made so far leave it (the draws lent to
        the tick loop and not used are given back first: :meth:`_settle`)."""
        self._settle()
        return self._rng

    def _replan(self) -> None:
        """Which sides the tick loop decides itself (``baselines.loop_plan``), for the
        policies in place now (a caller may replace them between steps), and the events
        it must return for."""
        self._settle()
        e, a = self.explorer_policy, self.alien_policy
        self._plan = baselines.loop_plan(self.config, e, a, self._trace is not None)
        if not draws_ahead_possible(self._rng):  # (a Generator given that cannot rewind)
            self._plan[P_A_ON] = 0.0
        self._stop = (0 if self._plan[P_E_ON] > 0 else EV_EXPLORER) | (
            0 if self._plan[P_A_ON] > 0 else EV_ALIEN
        )
        self._planned = (e, a)

    def _lend(self) -> None:
        """Draws for the aliens' decisions in the tick loop, taken ahead (if it makes them
        and none are lent)."""
        if self._half is None and self._plan[P_A_ON] > 0:
            self._half, self._draws = draw_ahead(self._rng, self._ahead)
            self._drawn[0] = 0

    def _settle(self) -> None:
        """Give the lent draws the loop has not used back to the Generator."""
        if self._half is not None:
            give_back(self._rng, self._half, int(self._drawn[0]), self._draws.shape[0])
            self._half, self._draws = None, np.zeros(0)
            self._drawn[0] = 0

    @property
    def done(self) -> bool:
        """The trial has ended (won, all explorers dead, or step limit)."""
        return bool(self.state.counters[C_DONE] > 0)

    @property
    def won(self) -> bool:
        """A living explorer reached the treasure's circling radius."""
        return bool(self.state.counters[C_WON] > 0)

    @property
    def tick(self) -> int:
        """Ticks simulated so far."""
        return self.state.tick

    # -------------------------------------------------------------------- running
    def step(self, n_ticks: int = 1, stop_at_decision: bool = True) -> int:
        """Advance up to ``n_ticks`` ticks; return the ticks run.

        Fewer ticks run if the trial ends, or (``stop_at_decision``, the default) when a
        side without a policy has a pending decision: the simulator then returns with
        :attr:`needs_explorer_decision` / :attr:`needs_alien_decision` set, before acting
        on that tick, so an external driver can loop ``apply_*_orders`` + ``step(n)``.
        The next call resumes from there whether or not orders were applied. With
        ``stop_at_decision=False`` the flag is only set and the ticks keep running.
        """
        if n_ticks < 0:
            raise ValueError(f"n_ticks: must be >= 0, got {n_ticks}")
        done_ticks = 0
        while done_ticks < n_ticks and not self.done:
            chunk = n_ticks - done_ticks
            if self._trace is not None:
                every = self._trace.every
                chunk = min(chunk, every - self.tick % every)
            if self.explorer_policy is not self._planned[0] or (
                self.alien_policy is not self._planned[1]
            ):
                self._replan()  # (a policy was replaced)
            self._lend()
            ev, ran = run_state(self.state, self._params, self._polys_e, self._polys_a,
                                self._post, chunk, self._skip_sense, self._stop,
                                self._contacts, self._plan, self._draws, self._drawn)  # fmt: skip
            if ev & EV_ALIEN and not ev & self._stop:  # the lent draws fell short
                self._settle()
                self._ahead *= 2
            done_ticks += ran
            self._skip_sense = False
            if self._trace is not None and (self.tick % self._trace.every == 0 or self.done):
                self._trace.frame(self.state)
            if ev & EV_DONE or self.done:
                break
            if ev & (EV_EXPLORER | EV_ALIEN):
                external = self._handle(ev)
                self._skip_sense = True
                if external and stop_at_decision:
                    break
        return done_ticks

    def run(self) -> TrialResult:
        """Run to the end of the trial and return its result."""
        while not self.done:
            self.step(self.config.step_limit)
        return self.result()

    def _handle(self, ev: int) -> bool:
        """Serve the events; return True if one waits for an external decision."""
        external = False
        explorers = (self.explorer_policy, self.explorer_view, self.apply_explorer_orders)
        if ev & EV_EXPLORER and self._serve(C_E_EVENT, *explorers):
            self.needs_explorer_decision = external = True
        aliens = (self.alien_policy, self.alien_view, self.apply_alien_orders)
        if ev & EV_ALIEN and self._serve(C_A_EVENT, *aliens):
            self.needs_alien_decision = external = True
        return external

    def _serve(self, counter: int, policy: Any, view: Any, apply: Any) -> bool:
        """Clear a side's pending event and let its policy decide; True if it has none
        (an external driver decides)."""
        self.state.counters[counter] = 0.0
        if policy is None:
            return True
        apply(policy.decide(view(), self.rng))
        return False

    def place_agents(
        self, explorers: npt.ArrayLike | None = None, aliens: npt.ArrayLike | None = None
    ) -> None:
        """Put the explorers and / or the aliens at the given ``(n, 2)`` positions before
        the first tick (a scene laid by hand: tests, the video's scene); the aliens'
        posts move with them. A ValueError names the argument on a wrong shape, a value
        off the map, or a simulator that has already run."""
        s, c = self.state, self.config
        if s.tick > 0:
            raise ValueError(f"place_agents: only before the first tick, got tick {s.tick}")
        n_e = c.n_explorers
        for name, given, rows in (("explorers", explorers, slice(0, n_e)),
                                  ("aliens", aliens, slice(n_e, None))):  # fmt: skip
            if given is None:
                continue
            pos = np.asarray(given, dtype=np.float64)
            size = rows.indices(c.n_agents)
            want = (size[1] - size[0], 2)
            if pos.shape != want:
                raise ValueError(f"place_agents: {name} must have shape {want}, got {pos.shape}")
            inside = (np.isfinite(pos).all() and (pos[:, 0] >= 0).all()
                      and (pos[:, 0] <= c.map_width).all() and (pos[:, 1] >= 0).all()
                      and (pos[:, 1] <= c.map_height).all())  # fmt: skip
            if not inside:
                raise ValueError(f"place_agents: {name} must lie on the map [0, {c.map_width}]"
                                 f" x [0, {c.map_height}]")  # fmt: skip
            s.pos[rows] = pos
        self._post = s.pos[n_e:].copy()
        self._contacts = list(contact_scratch(c.n_agents))  # (made again where they stand)
        if self._trace is not None:
            self._trace = TraceRecorder(self._trace.every)
            self._trace.frame(s)

    # -------------------------------------------------------------- views, orders
    def explorer_view(self) -> contract.ExplorerView:
        """What the explorers can know now."""
        return explorer_view(self.state, self.config)

    def alien_view(self) -> contract.AlienView:
        """What the aliens can know now."""
        return alien_view(self.state, self.config)

    def apply_explorer_orders(self, orders: contract.ExplorerOrders) -> None:
        """Put explorer orders in force; charge their communication rounds (one decision).

        The formation units are fixed here (:func:`units.formation_units`): living
        ADVANCE explorers sharing group, target and observation-graph cluster.
        """
        s, c = self.state, self.config
        n_e = s.n_explorers
        orders.validate(n_e, s.n_aliens)
        counted = s.alive if orders.decided is None else s.alive[:n_e] & orders.decided
        put_explorer_orders(s.group, s.target, s.move, s.formation, n_e, orders.formation,
                            orders.target, orders.group, orders.move, counted, s.counters,
                            s.new_pending, s.died_pending)  # fmt: skip
        formation_units(s.pos, s.alive, s.group, s.target, s.move, n_e,
                        c.explorer_sensing_range, s.unit)  # fmt: skip
        charge_communication(s.alive, s.energy, orders.comm_rounds, c.communication_cost,
                             s.counters, n_e)  # fmt: skip
        self.needs_explorer_decision = False
        if self._trace is not None:
            self._trace.decision(s, _knowledge(self.explorer_policy))

    def apply_alien_orders(self, orders: contract.AlienOrders) -> None:
        """Put alien orders in force (aliens do not communicate: no energy charged)."""
        s = self.state
        n_e = s.n_explorers
        orders.validate(s.n_aliens, n_e)
        put_alien_orders(s.target, s.mode, n_e, orders.target, orders.mode, s.counters)
        self.needs_alien_decision = False

    # -------------------------------------------------------------------- results
    def trace(self) -> Trace | None:
        """The trace recorded so far (``None`` if tracing is off)."""
        if self._trace is None:
            return None
        self._trace.frame(self.state)
        return self._trace.build(self.state, self.config)

    def result(self) -> TrialResult:
        """The trial's result so far (final once :attr:`done`)."""
        s, c = self.state, self.config
        n_e = s.n_explorers
        k = s.counters
        alive_e = s.alive[:n_e]
        return TrialResult(
            won=self.won,
            steps=s.tick,
            timed_out=bool(k[C_TIMED_OUT] > 0),
            n_explorers=c.n_explorers,
            n_aliens=c.n_aliens,
            explorer_energy_spent=float(k[C_E_ENERGY]),
            alien_energy_spent=float(k[C_A_ENERGY]),
            explorer_hp_spent=float(k[C_E_HP]),
            alien_hp_spent=float(k[C_A_HP]),
            explorers_lost=int(n_e - alive_e.sum()),
            aliens_killed=int(s.n_aliens - s.alive[n_e:].sum()),
            explorer_move_steps=float(k[C_E_MOVES]),
            alien_move_steps=float(k[C_A_MOVES]),
            explorer_attacks=int(k[C_E_ATTACKS]),
            alien_attacks=int(k[C_A_ATTACKS]),
            decisions=int(k[C_DECISIONS]),
            alien_decisions=int(k[C_A_DECISIONS]),
            communication_rounds=int(k[C_COMM]),
            explorers_alive=int(alive_e.sum()),
            aliens_alive=int(s.alive[n_e:].sum()),
            explorer_mean_energy=float(s.energy[:n_e][alive_e].mean()) if alive_e.any() else 0.0,
            explorer_mean_hp=float(s.hp[:n_e][alive_e].mean()) if alive_e.any() else 0.0,
            attack_orders=int(k[C_ATTACK_ORDERS]),
            defend_orders=int(k[C_DEFEND_ORDERS]),
            disengaged_at=int(k[C_DISENGAGE_TICK]) if k[C_DISENGAGED] > 0 else -1,
            world=c.world,
            policy=self.explorer_policy.name if self.explorer_policy else "external",
            alien_policy=self.alien_policy.name if self.alien_policy else "external",
        )


def _knowledge(policy: contract.ExplorerPolicy | None) -> contract.DecisionKnowledge | None:
    """What the deciders of the policy's last decision knew (the contract's optional
    ``last_knowledge``); None for a policy without it, or orders given from outside."""
    last = getattr(policy, "last_knowledge", None)
    return None if last is None else last()


def run_trial(
    config: ExploreConfig,
    explorer_policy: contract.ExplorerPolicy,
    alien_policy: contract.AlienPolicy,
    rng_or_seed: RngLike,
) -> TrialResult:
    """Play one trial to the end; the experiments layer's entry point."""
    return Simulator(config, explorer_policy, alien_policy, rng_or_seed, trace_every=0).run()


def trace_trial(
    config: ExploreConfig,
    explorer_policy: contract.ExplorerPolicy,
    alien_policy: contract.AlienPolicy,
    rng_or_seed: RngLike,
    trace_every: int = 10,
) -> tuple[TrialResult, Trace]:
    """Play one trial, recording a :class:`Trace` every ``trace_every`` ticks (> 0)."""
    if trace_every < 1:
        raise ValueError(f"trace_every: must be >= 1, got {trace_every}")
    sim = Simulator(config, explorer_policy, alien_policy, rng_or_seed, trace_every)
    result = sim.run()
    trace = sim.trace()
    assert trace is not None
    return result, trace

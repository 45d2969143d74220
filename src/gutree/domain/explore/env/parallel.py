"""The Explore domain as a PettingZoo ``ParallelEnv`` (``explore_env_v1``).

A thin layer over :class:`~gutree.domain.explore.sim.Simulator`: an env step turns each
agent's discrete macro-action into orders (:mod:`.observations`), hands them to the simulator
(``apply_explorer_orders`` / ``apply_alien_orders``), runs ``ticks_per_step`` ticks (a
learner's decision event inside the step is served at its tick from the actions held;
``step_mode="until-decision"`` ends the step there instead) and reads observations,
rewards and terminations off the simulator's arrays. No rule of the game is coded here.

Versions (the env's own, apart from the world's ``ExploreConfig.world``, which
``metadata["world"]`` and :attr:`ExploreParallelEnv.world` give): ``explore_env_v1`` makes
a step exactly ``ticks_per_step`` ticks; the env's first version (whose metadata said
``explore_v0``) ended a step at the learners' next decision event, kept as
``step_mode="until-decision"``. Spaces, the action table, the observation layout and the reward are
in :mod:`.spaces` and ``docs/env.md``. At an episode's end every agent's info carries
the outcome and the costs (:mod:`.episode`).

>>> from gutree.domain.explore.env.parallel import parallel_env
>>> env = parallel_env(learnable="both", config={"n_explorers": 5, "n_aliens": 5})
>>> obs, infos = env.reset(seed=0)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from pettingzoo import AECEnv, ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec, parallel_to_aec_wrapper

from gutree.domain.explore.baselines import NearestExplorers, SelfInterestedAliens
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.contract import AlienOrders, ExplorerOrders
from gutree.domain.explore.env.episode import episode_info
from gutree.domain.explore.env.observations import (
    alien_orders,
    build_obs,
    build_state,
    explorer_orders,
    pack_env_params,
    pack_reward_weights,
    step_report,
)
from gutree.domain.explore.env.spaces import (
    N_ALIEN_ACTIONS,
    N_EXPLORER_ACTIONS,
    EnvConfig,
    make_spaces,
)
from gutree.domain.explore.env.viewer import HumanViewer
from gutree.domain.explore.sim.simulator import Simulator
from gutree.domain.explore.sim.state import C_TIMED_OUT

ObsDict = dict[str, np.ndarray]
StepResult = tuple[
    ObsDict, dict[str, float], dict[str, bool], dict[str, bool], dict[str, dict[str, Any]]
]
RENDER_MODES = ("human", "rgb_array")
#: The env's versioned name (PettingZoo's convention; the world has its own version).
ENV_NAME = "explore_env_v1"


def _world(config: ExploreConfig | Mapping[str, Any] | None) -> ExploreConfig:
    if config is None:
        return ExploreConfig()
    if isinstance(config, ExploreConfig):
        return config
    return ExploreConfig.from_dict(config)


@dataclass(frozen=True, slots=True)
class _Buffers:
    """The env's fixed arrays, built once (:meth:`ExploreParallelEnv._build_buffers`)."""

    #: the kernels' config vector (:func:`~.observations.pack_env_params`)
    q: np.ndarray
    #: the reward weights (:func:`~.observations.pack_reward_weights`)
    weights: np.ndarray
    #: every agent's last action (global index)
    actions: np.ndarray
    #: the explorers' formation, target, group and move orders being built
    explorer_orders: np.ndarray
    #: the aliens' target and mode orders being built
    alien_orders: np.ndarray
    #: communication rounds charged per explorer
    comm: np.ndarray
    #: per live agent: reward, terminated, truncated
    reward: np.ndarray
    term: np.ndarray
    trunc: np.ndarray


class ExploreParallelEnv(ParallelEnv[str, np.ndarray, int]):  # type: ignore[misc]
    """Explorers vs aliens with discrete macro-actions (see the module docstring).

    Parameters
    ----------
    config
        The world: an :class:`ExploreConfig`, a mapping for ``ExploreConfig.from_dict``,
        or ``None`` for the paper's defaults (25 vs 25).
    render_mode
        ``None``, ``"rgb_array"`` (:meth:`render` returns the frame) or ``"human"``
        (:meth:`render` shows it in a matplotlib window, without blocking).
    trace_every
        Record a simulator trace every ``k`` ticks (0 = off), for
        :func:`gutree.render.render_replay` via :meth:`trace`.
    **options
        Fields of :class:`~gutree.domain.explore.env.spaces.EnvConfig`.
    """

    #: PettingZoo's metadata; an instance adds ``"world"``, the world it plays.
    metadata: ClassVar[dict[str, Any]] = {
        "render_modes": list(RENDER_MODES),
        "name": ENV_NAME,
        "is_parallelizable": True,
        "render_fps": 10,
    }
    #: The world's constants (``penv.world`` is the world's name).
    config: ExploreConfig

    def __init__(
        self,
        config: ExploreConfig | Mapping[str, Any] | None = None,
        render_mode: str | None = None,
        trace_every: int = 0,
        **options: Any,
    ) -> None:
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ValueError(f"render_mode: must be None or one of {RENDER_MODES}, "
                             f"got {render_mode!r}")  # fmt: skip
        self.config = _world(config)
        self.options = EnvConfig.from_dict(options)
        # PettingZoo reads env.metadata; this instance's copy also names its world
        self.metadata = {**type(self).metadata, "world": self.config.world}  # type: ignore[misc]
        self.render_mode = render_mode
        self.trace_every = int(trace_every)
        self._n_e = self.config.n_explorers
        self._build_agents()
        self._build_spaces()
        self._buf = self._build_buffers()
        self._viewer: HumanViewer | None = None
        self._seedseq: np.random.SeedSequence | None = None
        self._sim: Simulator | None = None
        self.agents: list[str] = []
        self._cycles = 0
        #: Env steps before truncation (0 = only the step limit); settable.
        self.max_cycles = self.options.max_cycles

    # ---------------------------------------------------------------- builders
    def _build_agents(self) -> None:
        """Agent names, which sides learn, and each name's global slot."""
        w, o = self.config, self.options
        names_e = [f"explorer_{i}" for i in range(w.n_explorers)]
        names_a = [f"alien_{j}" for j in range(w.n_aliens)]
        self._learn_e = o.learnable in ("explorers", "both")
        self._learn_a = o.learnable in ("aliens", "both")
        self.possible_agents = (names_e if self._learn_e else []) + (
            names_a if self._learn_a else []
        )
        self._slot = {a: i for i, a in enumerate(names_e + names_a)}
        self._global_all = np.array([self._slot[a] for a in self.possible_agents], np.int64)

    def _build_spaces(self) -> None:
        """One observation Box and one Discrete action space per agent, the state Box."""
        obs_box, act_e, act_a, self.state_space = make_spaces(self.options, self.config)
        self.observation_spaces = {
            a: spaces.Box(obs_box.low, obs_box.high, dtype=np.float32) for a in self.possible_agents
        }
        self.action_spaces = {
            a: spaces.Discrete(act_e.n if a.startswith("explorer") else act_a.n)
            for a in self.possible_agents
        }

    def _build_buffers(self) -> _Buffers:
        w, n = self.config, self.config.n_agents
        return _Buffers(
            q=pack_env_params(w),
            weights=pack_reward_weights(self.options, w),
            actions=np.zeros(n, dtype=np.int64),
            explorer_orders=np.zeros((4, w.n_explorers), dtype=np.int64),
            alien_orders=np.zeros((2, w.n_aliens), dtype=np.int64),
            comm=np.zeros(w.n_explorers, dtype=np.int64),
            reward=np.zeros(n),
            term=np.zeros(n, dtype=np.bool_),
            trunc=np.zeros(n, dtype=np.bool_),
        )

    @property
    def world(self) -> str:
        """The name of the world this env plays (``ExploreConfig.world``, e.g.
        ``"explore_v1"``); its constants are :attr:`config`."""
        return self.config.world

    # ------------------------------------------------------------------ spaces
    def observation_space(self, agent: str) -> spaces.Space[Any]:
        """The agent's observation Box (the same object on every call)."""
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space[Any]:
        """The agent's Discrete action space (the same object on every call)."""
        return self.action_spaces[agent]

    @property
    def simulator(self) -> Simulator:
        """The simulator of the current episode (after :meth:`reset`)."""
        if self._sim is None:
            raise RuntimeError(f"{ENV_NAME}: call reset() before using the env")
        return self._sim

    # ------------------------------------------------------------------- reset
    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[ObsDict, dict[str, dict[str, Any]]]:
        """Start an episode; ``seed`` fixes it (one Generator from a SeedSequence).

        Without a seed the next episode draws from the last seed's SeedSequence (a new
        child each reset), or from fresh OS entropy if no seed was ever given.
        """
        del options
        if seed is not None:
            self._seedseq = np.random.SeedSequence(int(seed))
        elif self._seedseq is None:
            self._seedseq = np.random.SeedSequence()
        rng = np.random.default_rng(self._seedseq.spawn(1)[0])
        e_pol = None if self._learn_e else NearestExplorers()
        a_pol = None if self._learn_a else SelfInterestedAliens()
        self._sim = Simulator(self.config, e_pol, a_pol, rng, trace_every=self.trace_every)
        self._buf.actions[:] = 0
        self._cycles = 0
        self.agents = self.possible_agents[:]
        self._live = self._global_all.copy()
        return self._observe(self._live), {a: {} for a in self.agents}

    # -------------------------------------------------------------------- step
    def step(self, actions: Mapping[str, Any]) -> StepResult:
        """Apply the macro-actions, run ``ticks_per_step`` ticks, report per agent.

        An agent without an action in ``actions`` keeps its previous one (initially 0).
        Phases: record the actions, turn them into orders (:meth:`_order_explorers`,
        :meth:`_order_aliens`), run the simulator (:meth:`_run_ticks`), report
        (:meth:`_report`).
        """
        sim = self.simulator
        if not self.agents:
            return {}, {}, {}, {}, {}
        slot, act = self._slot, self._buf.actions
        for name, a in actions.items():
            act[slot[name]] = a
        s = sim.state
        hp0, en0, alive0 = s.hp.copy(), s.energy.copy(), s.alive.copy()  # before comm costs
        self._give_orders(sim)
        self._run_ticks(sim)
        self._cycles += 1
        return self._report(hp0, en0, alive0)

    def _give_orders(self, sim: Simulator) -> None:
        """The learning sides' held actions as orders (handed over where they changed)."""
        if self._learn_e:
            self._order_explorers(sim)
        if self._learn_a:
            self._order_aliens(sim)

    def _run_ticks(self, sim: Simulator) -> None:
        """Run the step's ticks (``step_mode``, :class:`~.spaces.EnvConfig`).

        ``"fixed"``: exactly ``ticks_per_step`` ticks unless the trial ends; where the
        simulator stops at a learning side's decision event, the held actions are turned
        into orders again (:meth:`_give_orders`: a rule such as "attack the nearest"
        re-targets) and the ticks go on. ``"until-decision"``: one
        ``Simulator.step(ticks_per_step)``, which stops at that event.
        """
        k = self.options.ticks_per_step
        if self.options.step_mode == "until-decision":
            sim.step(k)
            return
        left = k
        for _ in range(2 * k + 2):  # each pass runs a tick or serves an event
            left -= sim.step(left)
            if left == 0 or sim.done:
                return
            self._give_orders(sim)
            sim.needs_explorer_decision = sim.needs_alien_decision = False
        raise RuntimeError(f"{ENV_NAME}: the simulator made no progress in one step")

    def _order_explorers(self, sim: Simulator) -> None:
        """The explorers' actions as orders; charged communication if they changed."""
        s, o, n_e, act = sim.state, self.options, self._n_e, self._buf.actions
        team = o.perception == "team"
        f, t, g, m = self._buf.explorer_orders  # start from the orders in force: changes
        f[:], t[:], g[:] = s.formation[:n_e], s.target[:n_e], s.group[:n_e]
        m[:] = s.move[:n_e]
        code = explorer_orders(act, s.pos, s.energy, s.hp, s.alive, n_e,
                               self.config.explorer_sensing_range**2, team, f, t, g, m)  # fmt: skip
        if code < 0:
            top = N_EXPLORER_ACTIONS - 1
            raise ValueError(f"actions: explorer actions must be integers in [0, {top}], "
                             f"got {act[:n_e].tolist()}")  # fmt: skip
        if code:
            comm = self._buf.comm
            comm[:] = np.where(s.alive[:n_e], o.comm_rounds, 0) if team else 0
            sim.apply_explorer_orders(ExplorerOrders(f, t, g, comm, m))

    def _order_aliens(self, sim: Simulator) -> None:
        """The aliens' actions as orders."""
        s, n_e, act = sim.state, self._n_e, self._buf.actions
        ta, ma = self._buf.alien_orders
        ta[:], ma[:] = s.target[n_e:], s.mode[n_e:]
        code = alien_orders(act, s.pos, s.energy, s.hp, s.alive, n_e,
                            self.config.alien_sensing_range**2, s.target, ta, ma)  # fmt: skip
        if code < 0:
            raise ValueError(f"actions: alien actions must be integers in [0, "
                             f"{N_ALIEN_ACTIONS - 1}], got {act[n_e:].tolist()}")  # fmt: skip
        if code:
            sim.apply_alien_orders(AlienOrders(ta, ma))

    def _report(self, hp0: np.ndarray, en0: np.ndarray, alive0: np.ndarray) -> StepResult:
        """Observations, rewards, terminations, truncations and infos of the agents that
        were in play; the agents that are done leave. At the episode's end every info
        carries :func:`~.episode.episode_info`."""
        sim, n_e, b = self.simulator, self._n_e, self._buf
        s = sim.state
        timed_out = bool(s.counters[C_TIMED_OUT] > 0)
        outcome = 0 if not sim.done else (1 if sim.won else -1)
        end = sim.done and not timed_out
        max_cut = self.max_cycles > 0 and self._cycles >= self.max_cycles
        cut = timed_out or max_cut
        live = self._live
        m = live.shape[0]
        reward, term_arr, trunc_arr = b.reward[:m], b.term[:m], b.trunc[:m]
        keep_n = step_report(live, hp0, en0, alive0, s.hp, s.energy, s.alive, n_e,
                             b.weights, outcome, end, cut, reward, term_arr, trunc_arr)  # fmt: skip
        names = self.agents
        obs = self._observe(live)
        rewards = dict(zip(names, reward.tolist(), strict=True))
        terms = dict(zip(names, term_arr.tolist(), strict=True))
        truncs = dict(zip(names, trunc_arr.tolist(), strict=True))
        if keep_n == 0:
            final = episode_info(sim, max_cut)
            infos: dict[str, dict[str, Any]] = {a: dict(final) for a in names}
        else:
            infos = {a: {} for a in names}
        if keep_n < m:
            keep = ~(term_arr | trunc_arr)
            self.agents = [a for a, k in zip(names, keep.tolist(), strict=True) if k]
            self._live = live[keep]
        return obs, rewards, terms, truncs, infos

    # ------------------------------------------------------------ observations
    def _time(self) -> float:
        return min(1.0, self.simulator.tick / self.config.step_limit)

    def _observe(self, live: np.ndarray) -> ObsDict:
        s, o = self.simulator.state, self.options
        out = np.empty((live.shape[0], o.obs_dim), dtype=np.float32)
        build_obs(out, live, s.pos, s.hp, s.energy, s.alive, s.formation, s.move, s.target,
                  self._n_e, self._buf.q, self._time(), o.k_allies, o.k_enemies,
                  o.perception == "team")  # fmt: skip
        return dict(zip(self.agents, out, strict=True))

    def state(self) -> np.ndarray:
        """The centralised state (``STATE_FIELDS`` for every agent, then the time)."""
        s = self.simulator.state
        out = np.empty(self.state_space.shape, dtype=np.float32)
        build_state(out, s.pos, s.hp, s.energy, s.alive, s.formation, s.move, self._n_e,
                    self._buf.q, self._time())  # fmt: skip
        return out

    # ------------------------------------------------------------- rendering
    def render(self) -> np.ndarray | None:
        """With ``render_mode="rgb_array"``, an ``(H, W, 3)`` uint8 frame; with
        ``"human"``, the frame shown in a matplotlib window (non-blocking; ``None``);
        else ``None``."""
        if self.render_mode is None:
            return None
        from gutree.render.frame import render_state  # lazy: optional rendering layer

        frame = render_state(self.simulator.state, self.config, caption=ENV_NAME)
        if self.render_mode == "rgb_array":
            return frame
        if self._viewer is None:
            self._viewer = HumanViewer(title=ENV_NAME)
        self._viewer.show(frame)
        return None

    def trace(self) -> Any:
        """The simulator's trace of this episode (``trace_every > 0``), else ``None``."""
        return self.simulator.trace()

    def close(self) -> None:
        """Release the episode (and close the window of ``render_mode="human"``)."""
        self._sim = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None


def parallel_env(**kwargs: Any) -> ExploreParallelEnv:
    """The PettingZoo ``ParallelEnv`` (see :class:`ExploreParallelEnv` for ``kwargs``)."""
    return ExploreParallelEnv(**kwargs)


def raw_env(**kwargs: Any) -> AECEnv[str, np.ndarray, int | None]:
    """The AEC version (``parallel_to_aec_wrapper`` over :func:`parallel_env`)."""
    return parallel_to_aec_wrapper(parallel_env(**kwargs))


def env(**kwargs: Any) -> AECEnv[str, np.ndarray, int | None]:
    """The AEC version with PettingZoo's order-enforcing wrapper."""
    return parallel_to_aec(parallel_env(**kwargs))


__all__ = ["ENV_NAME", "ExploreParallelEnv", "env", "parallel_env", "raw_env"]

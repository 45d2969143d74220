"""Compact trace of a trial, for replays (``gutree.render``) and debugging.

Format (:class:`Trace`, all numpy arrays; ``F`` frames, ``n = n_e + n_a`` agents in the
simulator's index order, explorers first; ``D`` explorer decisions):

================  ==============  =====================================================
field             shape / dtype   meaning
================  ==============  =====================================================
every             int             a frame every ``every`` ticks (plus tick 0 and the
                                  final tick)
ticks             (F,) int64      tick of each frame (state *after* that many ticks)
positions         (F, n, 2) f32   positions
hp, energy        (F, n) f32      HP and energy
alive             (F, n) bool     alive flags
formation         (F, n) int8     PATROL 0, ATTACK 1, DEFEND 2, CIRCLE 3 (aliens 0)
target            (F, n) int16    opposing-side index or -1
group             (F, n) int8     explorer group
decision_ticks    (D,) int64      ticks at which the explorers' policy decided
decision_formation, decision_target, decision_group
                  (D, n_e) int16  the orders of each decision
n_explorers       int
n_aliens          int
treasure, start   (2,) f64        points
mountains         (M, K, 2) f64   mountain polygons (not inflated)
map_size          (2,) f64        width, height
circling_radius   float
================  ==============  =====================================================

:meth:`Trace.save` / :meth:`Trace.load` store it as one ``.npz`` file.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.state import ExploreState


@dataclass(frozen=True)
class Trace:
    """A recorded trial (see the module docstring for the format)."""

    # the frames
    every: int
    ticks: NDArray[np.int64]
    positions: NDArray[np.float32]
    hp: NDArray[np.float32]
    energy: NDArray[np.float32]
    alive: NDArray[np.bool_]
    formation: NDArray[np.int8]
    target: NDArray[np.int16]
    group: NDArray[np.int8]
    # the scene
    n_explorers: int
    n_aliens: int
    treasure: NDArray[np.float64]
    start: NDArray[np.float64]
    mountains: NDArray[np.float64]
    map_size: NDArray[np.float64]
    circling_radius: float
    # the decisions
    decision_ticks: NDArray[np.int64]
    decision_formation: NDArray[np.int16]
    decision_target: NDArray[np.int16]
    decision_group: NDArray[np.int16]

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.ticks.shape[0])

    def save(self, path: str | Path) -> None:
        """Write the trace as a ``.npz`` file."""
        arrays = {f.name: np.asarray(getattr(self, f.name)) for f in dataclasses.fields(self)}
        np.savez_compressed(Path(path), **arrays)  # type: ignore[arg-type]

    @classmethod
    def load(cls, path: str | Path) -> Trace:
        """Read a trace written by :meth:`save`."""
        with np.load(Path(path)) as z:
            kw = {f.name: z[f.name] for f in dataclasses.fields(cls)}
        for name in ("every", "n_explorers", "n_aliens"):
            kw[name] = int(kw[name])
        kw["circling_radius"] = float(kw["circling_radius"])
        return cls(**kw)


@dataclass
class TraceRecorder:
    """Accumulates frames and decisions while a :class:`Simulator` runs."""

    every: int
    frames: list[tuple[Any, ...]] = field(default_factory=list)
    decisions: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = field(default_factory=list)

    def frame(self, s: ExploreState) -> None:
        """Record the state (skipped if the last frame has the same tick)."""
        if self.frames and int(self.frames[-1][0]) == s.tick:
            return
        self.frames.append((
            np.int64(s.tick), s.pos.astype(np.float32), s.hp.astype(np.float32),
            s.energy.astype(np.float32), s.alive.copy(), s.formation.astype(np.int8),
            s.target.astype(np.int16), s.group.astype(np.int8),
        ))  # fmt: skip

    def decision(self, s: ExploreState) -> None:
        """Record the explorers' orders now in force."""
        n_e = s.n_explorers
        self.decisions.append((s.tick, s.formation[:n_e].astype(np.int16),
                               s.target[:n_e].astype(np.int16),
                               s.group[:n_e].astype(np.int16)))  # fmt: skip

    def build(self, s: ExploreState, config: ExploreConfig) -> Trace:
        """Freeze into a :class:`Trace`."""
        n_e, n = s.n_explorers, s.pos.shape[0]
        cols: list[tuple[Any, ...]] = (
            list(zip(*self.frames, strict=True)) if self.frames else [()] * 8
        )
        dec = list(zip(*self.decisions, strict=True)) if self.decisions else None

        def stack(i: int, shape: tuple[int, ...], dtype: type) -> np.ndarray:
            return np.stack(cols[i]) if self.frames else np.zeros((0, *shape), dtype=dtype)

        def dstack(i: int) -> np.ndarray:
            return np.stack(dec[i]) if dec else np.zeros((0, n_e), dtype=np.int16)

        return Trace(
            every=self.every,
            ticks=np.asarray(cols[0], dtype=np.int64),
            positions=stack(1, (n, 2), np.float32),
            hp=stack(2, (n,), np.float32),
            energy=stack(3, (n,), np.float32),
            alive=stack(4, (n,), np.bool_),
            formation=stack(5, (n,), np.int8),
            target=stack(6, (n,), np.int16),
            group=stack(7, (n,), np.int8),
            decision_ticks=np.asarray(dec[0] if dec else [], dtype=np.int64),
            decision_formation=dstack(1),
            decision_target=dstack(2),
            decision_group=dstack(3),
            n_explorers=n_e,
            n_aliens=s.n_aliens,
            treasure=np.array([config.treasure_x, config.treasure_y]),
            start=np.array([config.start_x, config.start_y]),
            mountains=mountain_polygons(config),
            map_size=np.array([config.map_width, config.map_height]),
            circling_radius=float(config.circling_radius),
        )

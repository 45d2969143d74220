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
details           TraceDetails    what a replay page needs beyond the frames (below);
                  or None         None for a trace saved before it existed
================  ==============  =====================================================

:class:`TraceDetails` (the per-frame fields explorers first, ``n_e`` of them):

================  ==============  =====================================================
move              (F, n_e) int8   ADVANCE 0, RETREAT 1, HOLD 2
unit              (F, n_e) int16  formation unit (-1: none: dead, RETREAT or HOLD)
need              (F, n_e) int8   needs level last sensed (0 met, 1 basic, 2 safety)
attacks           (F, n) int32    attacks made so far (a rise: a hit since the last
                                  frame, on the target of that frame)
knowledge         (D,) tuple      per decision, what its deciders knew
                                  (:class:`~gutree.domain.explore.contract.
                                  DecisionKnowledge`, None when the policy has none)
disengaged_at     int             tick of the disengagement, -1 if none
================  ==============  =====================================================

The details are kept apart from the frame arrays so that the trace's arrays (and the
golden record that hashes them) are what they were before the details existed.

:meth:`Trace.save` / :meth:`Trace.load` store it as one ``.npz`` file.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.contract import DecisionKnowledge
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.state import C_DISENGAGE_TICK, C_DISENGAGED, ExploreState

#: The fields of :class:`DecisionKnowledge`, in order (how :meth:`Trace.save` flattens it).
_KNOWLEDGE_FIELDS = tuple(f.name for f in dataclasses.fields(DecisionKnowledge))
#: Prefix of the details' names in a saved trace, and the name of its meta data.
_DETAILS = "details."
_META = "meta.json"


@dataclass(frozen=True)
class TraceDetails:
    """What a replay page needs beyond the frames (see the module docstring)."""

    move: np.ndarray  # (F, n_e) int8
    unit: np.ndarray  # (F, n_e) int16
    need: np.ndarray  # (F, n_e) int8
    attacks: np.ndarray  # (F, n) int32
    knowledge: tuple[DecisionKnowledge | None, ...]
    disengaged_at: int = -1

    @property
    def has_knowledge(self) -> bool:
        """True when at least one decision records what its deciders knew."""
        return any(k is not None for k in self.knowledge)

    def arrays(self) -> dict[str, np.ndarray]:
        """Flat named arrays (:meth:`Trace.save`): each knowledge field concatenated over
        the decisions, with its lengths (``<field>.len``, -1 for a decision without)."""
        out: dict[str, np.ndarray] = {
            name: np.asarray(getattr(self, name)) for name in ("move", "unit", "need", "attacks")
        }
        out["disengaged_at"] = np.asarray(self.disengaged_at)
        for name in _KNOWLEDGE_FIELDS:
            parts = [None if k is None else np.asarray(getattr(k, name)) for k in self.knowledge]
            out[name + ".len"] = np.array([-1 if p is None else len(p) for p in parts], np.int64)
            present = [p for p in parts if p is not None]
            shape, dtype = ((0, 5), np.float64) if name.endswith("_state") else ((0,), np.int64)
            out[name] = np.concatenate(present) if present else np.zeros(shape, dtype)
        return out

    @classmethod
    def from_arrays(cls, z: Mapping[str, np.ndarray]) -> TraceDetails:
        """Inverse of :meth:`arrays`."""
        fields: dict[str, list[np.ndarray | None]] = {}
        for name in _KNOWLEDGE_FIELDS:
            lengths = z[name + ".len"].tolist()
            ends = np.cumsum([max(n, 0) for n in lengths]).tolist()
            fields[name] = [
                None if n < 0 else z[name][end - n : end]
                for n, end in zip(lengths, ends, strict=True)
            ]
        knowledge = tuple(
            None if values[0] is None else DecisionKnowledge(*values)
            for values in zip(*(fields[n] for n in _KNOWLEDGE_FIELDS), strict=True)
        )
        return cls(z["move"], z["unit"], z["need"], z["attacks"], knowledge,
                   int(z["disengaged_at"]))  # fmt: skip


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
    # what a replay page needs beyond the frames (None: a trace saved before it existed)
    details: TraceDetails | None = None

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.ticks.shape[0])

    def save(self, path: str | Path, meta: Mapping[str, Any] | None = None) -> None:
        """Write the trace as a ``.npz`` file, with ``meta`` (JSON-ready: e.g. the trial's
        spec) if given (:meth:`load_meta` reads it)."""
        arrays = {
            f.name: np.asarray(getattr(self, f.name))
            for f in dataclasses.fields(self)
            if f.name != "details"
        }
        if self.details is not None:
            arrays.update({_DETAILS + k: v for k, v in self.details.arrays().items()})
        if meta is not None:
            arrays[_META] = np.frombuffer(json.dumps(dict(meta)).encode("utf-8"), np.uint8)
        np.savez_compressed(Path(path), **arrays)  # type: ignore[arg-type]

    @staticmethod
    def load_meta(path: str | Path) -> dict[str, Any] | None:
        """The ``meta`` a trace file was saved with (None if none)."""
        with np.load(Path(path)) as z:
            if _META not in z.files:
                return None
            meta: dict[str, Any] = json.loads(z[_META].tobytes().decode("utf-8"))
        return meta

    @classmethod
    def load(cls, path: str | Path) -> Trace:
        """Read a trace written by :meth:`save` (``details`` None if it has none)."""
        with np.load(Path(path)) as z:
            kw: dict[str, Any] = {
                f.name: z[f.name] for f in dataclasses.fields(cls) if f.name != "details"
            }
            names = [n[len(_DETAILS) :] for n in z.files if n.startswith(_DETAILS)]
            if names:
                kw["details"] = TraceDetails.from_arrays({n: z[_DETAILS + n] for n in names})
        for name in ("every", "n_explorers", "n_aliens"):
            kw[name] = int(kw[name])
        kw["circling_radius"] = float(kw["circling_radius"])
        return cls(**kw)


class _Rows:
    """Rows appended one at a time to arrays that double when full: a frame is copied into
    place (cast as ``astype`` casts), no small arrays made every tick and stacked at the
    end; :meth:`column` is the filled rows of one array."""

    def __init__(self, dtypes: tuple[type, ...]) -> None:
        self.n = 0
        self._dtypes = dtypes
        self._arrays: list[np.ndarray] = []

    def append(self, *row: Any) -> None:
        """Add a row (one value or array a column, the same shapes every row)."""
        if not self._arrays:
            self._arrays = [np.empty((64, *np.shape(v)), dtype=d)
                            for v, d in zip(row, self._dtypes, strict=True)]  # fmt: skip
        elif self.n == self._arrays[0].shape[0]:
            self._arrays = [np.concatenate([a, np.empty_like(a)]) for a in self._arrays]
        for a, v in zip(self._arrays, row, strict=True):
            a[self.n] = v
        self.n += 1

    def last(self, i: int) -> Any:
        """Column ``i`` of the last row."""
        return self._arrays[i][self.n - 1]

    def column(self, i: int, shape: tuple[int, ...]) -> np.ndarray:
        """The filled rows of column ``i`` (its own copy); ``(0, *shape)`` if none."""
        if self.n == 0:
            return np.zeros((0, *shape), dtype=self._dtypes[i])
        return self._arrays[i][: self.n].copy()


#: The dtypes of a frame's columns (tick, positions, HP, energy, alive, formation, target,
#: group) and of its details' (move, unit, need, attacks).
_FRAME_DTYPES = (np.int64, np.float32, np.float32, np.float32, np.bool_, np.int8, np.int16,
                 np.int8)  # fmt: skip
_EXTRA_DTYPES = (np.int8, np.int16, np.int8, np.int32)


@dataclass
class TraceRecorder:
    """Accumulates frames and decisions while a :class:`Simulator` runs."""

    every: int
    frames: _Rows = field(default_factory=lambda: _Rows(_FRAME_DTYPES))
    decisions: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = field(default_factory=list)
    extras: _Rows = field(default_factory=lambda: _Rows(_EXTRA_DTYPES))
    knowledge: list[DecisionKnowledge | None] = field(default_factory=list)

    def frame(self, s: ExploreState) -> None:
        """Record the state (skipped if the last frame has the same tick)."""
        if self.frames.n and int(self.frames.last(0)) == s.tick:
            return
        self.frames.append(s.tick, s.pos, s.hp, s.energy, s.alive, s.formation, s.target,
                           s.group)  # fmt: skip
        n_e = s.n_explorers
        self.extras.append(s.move[:n_e], s.unit[:n_e], s.need, s.attacks)

    def decision(self, s: ExploreState, knowledge: DecisionKnowledge | None = None) -> None:
        """Record the explorers' orders now in force, and what their deciders knew."""
        n_e = s.n_explorers
        self.decisions.append((s.tick, s.formation[:n_e].astype(np.int16),
                               s.target[:n_e].astype(np.int16),
                               s.group[:n_e].astype(np.int16)))  # fmt: skip
        self.knowledge.append(knowledge)

    def _details(self, s: ExploreState) -> TraceDetails:
        n_e, n = s.n_explorers, s.pos.shape[0]
        shapes = ((n_e,), (n_e,), (n_e,), (n,))
        move, unit, need, attacks = (self.extras.column(i, shapes[i]) for i in range(4))
        disengaged = s.counters[C_DISENGAGED] > 0
        return TraceDetails(move, unit, need, attacks, tuple(self.knowledge),
                            int(s.counters[C_DISENGAGE_TICK]) if disengaged else -1)  # fmt: skip

    def build(self, s: ExploreState, config: ExploreConfig) -> Trace:
        """Freeze into a :class:`Trace`."""
        n_e, n = s.n_explorers, s.pos.shape[0]
        dec = list(zip(*self.decisions, strict=True)) if self.decisions else None
        column = self.frames.column

        def dstack(i: int) -> np.ndarray:
            return np.stack(dec[i]) if dec else np.zeros((0, n_e), dtype=np.int16)

        return Trace(
            every=self.every,
            ticks=column(0, ()),
            positions=column(1, (n, 2)),
            hp=column(2, (n,)),
            energy=column(3, (n,)),
            alive=column(4, (n,)),
            formation=column(5, (n,)),
            target=column(6, (n,)),
            group=column(7, (n,)),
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
            details=self._details(s),
        )

"""The knowledge summary: what a deciding explorer (or cluster, or team) knows.

One :class:`KnowledgeSummary` lists, for each known explorer and alien, its id, position
``(x, y)``, HP, energy and unit attack cost. The same Explore GUT serves an individual
explorer (NC: the explorer itself and the aliens it perceives), a local cluster (PC) and
the whole team (FC). :class:`BatchedSummary` stacks B summaries with padding masks so that
B decisions are one batched tree call.

JSON format (``docs/explore-gut.md``)::

    {
      "format": "gutree-knowledge-summary/1",      # optional
      "self_id": 0,                                # optional: the deciding explorer
      "explorers": [{"id": 0, "x": 10.0, "y": 5.0, "hp": 100, "energy": 100,
                     "attack_cost": 0.01}, ...],   # attack_cost optional (0.01)
      "aliens":    [{"id": 7, "x": 40.0, "y": 9.0, "hp": 100, "energy": 100,
                     "attack_cost": 0.03}, ...]    # attack_cost optional (0.03)
    }

A file may also hold a JSON list of such objects (a batch), or the document ``gutree
decide --json`` prints (:data:`DECISIONS_FORMAT`: ``{"format": "gutree-decisions/1",
"summaries": [...], "decisions": [...]}``), whose summaries are read back, so that the
command's output is also its input.
"""

from __future__ import annotations

import functools
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.contract import DecisionKnowledge

FORMAT = "gutree-knowledge-summary/1"
#: Default unit attack costs (paper, Experiments: one attack costs 0.01 / 0.03 energy).
DEFAULT_ATTACK_COST = {"explorers": 0.01, "aliens": 0.03}
_AGENT_KEYS = ("id", "x", "y", "hp", "energy", "attack_cost")
_TOP_KEYS = ("format", "self_id", "explorers", "aliens")
#: The document ``gutree decide --json`` prints: the summaries and their decisions.
DECISIONS_FORMAT = "gutree-decisions/1"
_DECISIONS_KEYS = ("format", "summaries", "decisions")

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class AgentTable:
    """Known agents of one side: ``ids (k,)``, ``xy (k, 2)``, ``hp``, ``energy``,
    ``attack_cost`` ``(k,)``."""

    ids: IntArray
    xy: FloatArray
    hp: FloatArray
    energy: FloatArray
    attack_cost: FloatArray

    def __len__(self) -> int:
        return int(self.ids.shape[0])

    @functools.cached_property
    def packed(self) -> FloatArray:
        """``(k, 5)`` columns x, y, hp, energy, attack_cost (used by :func:`stack`)."""
        return np.column_stack([self.xy, self.hp, self.energy, self.attack_cost])

    @classmethod
    def build(
        cls,
        side: str,
        ids: Sequence[int] | npt.ArrayLike,
        xy: npt.ArrayLike,
        hp: npt.ArrayLike,
        energy: npt.ArrayLike,
        attack_cost: npt.ArrayLike,
    ) -> AgentTable:
        """Validate and build a table; ``side`` names the field in error messages."""
        ids_a = np.asarray(ids, dtype=np.int64).reshape(-1)
        k = ids_a.shape[0]
        xy_a = np.asarray(xy, dtype=np.float64).reshape(k, 2) if k else np.zeros((0, 2))
        cols = {}
        for name, value in (("hp", hp), ("energy", energy), ("attack_cost", attack_cost)):
            arr = np.asarray(value, dtype=np.float64).reshape(-1)
            if arr.shape[0] != k:
                raise ValueError(f"summary.{side}.{name}: expected {k} values, got {arr.shape[0]}")
            if not np.all(np.isfinite(arr)) or np.any(arr < 0):
                raise ValueError(
                    f"summary.{side}.{name}: must be finite and >= 0, got {arr.tolist()}"
                )
            cols[name] = arr
        if not np.all(np.isfinite(xy_a)):
            raise ValueError(f"summary.{side}.xy: positions must be finite")
        if len(set(ids_a.tolist())) != k:
            raise ValueError(f"summary.{side}.id: ids must be unique, got {ids_a.tolist()}")
        return cls(ids_a, xy_a, cols["hp"], cols["energy"], cols["attack_cost"])


@dataclass(frozen=True, eq=False)
class KnowledgeSummary:
    """What one decider knows: the explorers (at least one) and the aliens (maybe none)."""

    explorers: AgentTable
    aliens: AgentTable
    self_id: int | None = None

    def __post_init__(self) -> None:
        if len(self.explorers) == 0:
            raise ValueError("summary.explorers: at least one explorer is required, got 0")
        if self.self_id is not None and self.self_id not in set(self.explorers.ids.tolist()):
            raise ValueError(f"summary.self_id: {self.self_id} is not among the explorers' ids")

    @property
    def n(self) -> int:
        """Number of known explorers."""
        return len(self.explorers)

    @property
    def m(self) -> int:
        """Number of known aliens."""
        return len(self.aliens)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> KnowledgeSummary:
        """Read the JSON format of this module; errors name the offending field."""
        if not isinstance(data, Mapping):
            raise ValueError(f"summary: expected a JSON object, got {type(data).__name__}")
        unknown = sorted(set(data) - set(_TOP_KEYS))
        if unknown:
            raise ValueError(f"summary: unknown key(s) {unknown}; allowed: {list(_TOP_KEYS)}")
        fmt = data.get("format", FORMAT)
        if fmt != FORMAT:
            raise ValueError(f"summary.format: expected {FORMAT!r}, got {fmt!r}")
        tables = {side: _table_from_list(side, data.get(side)) for side in ("explorers", "aliens")}
        self_id = data.get("self_id")
        if self_id is not None and (isinstance(self_id, bool) or not isinstance(self_id, int)):
            raise ValueError(f"summary.self_id: must be an integer or null, got {self_id!r}")
        return cls(tables["explorers"], tables["aliens"], self_id)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict in the format :meth:`from_dict` reads."""
        out: dict[str, Any] = {"format": FORMAT}
        if self.self_id is not None:
            out["self_id"] = int(self.self_id)
        for side, t in (("explorers", self.explorers), ("aliens", self.aliens)):
            out[side] = [
                {
                    "id": int(t.ids[i]),
                    "x": float(t.xy[i, 0]),
                    "y": float(t.xy[i, 1]),
                    "hp": float(t.hp[i]),
                    "energy": float(t.energy[i]),
                    "attack_cost": float(t.attack_cost[i]),
                }
                for i in range(len(t))
            ]
        return out


def _number(where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{where}: must be a finite number, got {value!r}")
    return float(value)


def _table_from_list(side: str, rows: Any) -> AgentTable:
    if rows is None:
        if side == "explorers":
            raise ValueError("summary.explorers: missing (a list of agents is required)")
        rows = []
    if not isinstance(rows, list):
        raise ValueError(f"summary.{side}: must be a list of agents, got {type(rows).__name__}")
    ids, xy, hp, energy, cost = [], [], [], [], []
    for i, row in enumerate(rows):
        where = f"summary.{side}[{i}]"
        if not isinstance(row, Mapping):
            raise ValueError(f"{where}: must be an object, got {type(row).__name__}")
        unknown = sorted(set(row) - set(_AGENT_KEYS))
        if unknown:
            raise ValueError(f"{where}: unknown key(s) {unknown}; allowed: {list(_AGENT_KEYS)}")
        missing = [k for k in ("id", "x", "y", "hp", "energy") if k not in row]
        if missing:
            raise ValueError(f"{where}: missing key(s) {missing}")
        if isinstance(row["id"], bool) or not isinstance(row["id"], int):
            raise ValueError(f"{where}.id: must be an integer, got {row['id']!r}")
        ids.append(row["id"])
        xy.append((_number(f"{where}.x", row["x"]), _number(f"{where}.y", row["y"])))
        hp.append(_number(f"{where}.hp", row["hp"]))
        energy.append(_number(f"{where}.energy", row["energy"]))
        cost.append(
            _number(f"{where}.attack_cost", row.get("attack_cost", DEFAULT_ATTACK_COST[side]))
        )
    return AgentTable.build(side, ids, np.array(xy).reshape(-1, 2), hp, energy, cost)


def _table(ids: npt.NDArray[np.int64], state: FloatArray) -> AgentTable:
    return AgentTable(
        np.asarray(ids, dtype=np.int64),
        np.asarray(state[:, 0:2], dtype=np.float64).reshape(-1, 2),
        np.asarray(state[:, 2], dtype=np.float64),
        np.asarray(state[:, 3], dtype=np.float64),
        np.asarray(state[:, 4], dtype=np.float64),
    )


def summaries_from_knowledge(knowledge: DecisionKnowledge) -> list[KnowledgeSummary]:
    """The deciders' summaries of one decision as a traced trial recorded them
    (:class:`~gutree.domain.explore.contract.DecisionKnowledge`), in their order: the same
    values the policy decided on, so :func:`decide_explore` gives its decision again."""
    k = knowledge
    out = []
    for b in range(k.n_summaries):
        e0, e1 = int(k.explorer_ptr[b]), int(k.explorer_ptr[b + 1])
        a0, a1 = int(k.alien_ptr[b]), int(k.alien_ptr[b + 1])
        own = int(k.self_id[b])
        out.append(
            KnowledgeSummary(
                _table(k.explorer_id[e0:e1], k.explorer_state[e0:e1]),
                _table(k.alien_id[a0:a1], k.alien_state[a0:a1]),
                None if own < 0 else own,
            )
        )
    return out


def load_summaries(path: str | Path) -> list[KnowledgeSummary]:
    """Read one summary (a JSON object) or a batch (a JSON list) from a file."""
    p = Path(path)
    try:
        data = json.loads(p.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{p}: not valid JSON ({exc.msg} at line {exc.lineno})") from exc
    return summaries_from_json(data, str(p))


def summaries_from_json(data: Any, where: str = "summary") -> list[KnowledgeSummary]:
    """The summaries of parsed JSON: one summary, a list of them, or a decisions document
    (:data:`DECISIONS_FORMAT`, the output of ``gutree decide --json``)."""
    if isinstance(data, Mapping) and data.get("format") == DECISIONS_FORMAT:
        unknown = sorted(set(data) - set(_DECISIONS_KEYS))
        if unknown:
            raise ValueError(f"{where}: unknown key(s) {unknown} in a {DECISIONS_FORMAT} "
                             f"document; allowed: {list(_DECISIONS_KEYS)}")  # fmt: skip
        data = data.get("summaries")
        if not isinstance(data, list):
            raise ValueError(f"{where}: a {DECISIONS_FORMAT} document needs a list 'summaries'")
    if isinstance(data, list):
        if not data:
            raise ValueError(f"{where}: the list of summaries is empty")
        return [KnowledgeSummary.from_dict(d) for d in data]
    return [KnowledgeSummary.from_dict(data)]


def dump_summaries(summaries: Sequence[KnowledgeSummary], path: str | Path) -> None:
    """Write summaries in the format :func:`load_summaries` reads (one object if one)."""
    items = [s.to_dict() for s in summaries]
    payload: Any = items[0] if len(items) == 1 else items
    Path(path).write_text(json.dumps(payload, indent=2) + "\n")


@dataclass(frozen=True, eq=False)
class BatchedSide:
    """One side of B summaries, padded to the largest count ``K``: arrays ``(B, K, ...)``."""

    xy: FloatArray  # (B, K, 2)
    hp: FloatArray  # (B, K)
    energy: FloatArray  # (B, K)
    attack_cost: FloatArray  # (B, K)
    mask: npt.NDArray[np.bool_]  # (B, K): True where an agent is present

    @property
    def count(self) -> FloatArray:
        """``(B,)`` number of agents present."""
        return np.asarray(self.mask.sum(axis=1), dtype=np.float64)


@dataclass(frozen=True, eq=False)
class BatchedSummary:
    """B summaries stacked with padding masks (see :func:`stack`).

    Masks are left-aligned: the agents present in state b are entries ``0..count-1``.
    """

    explorers: BatchedSide
    aliens: BatchedSide

    @property
    def batch_size(self) -> int:
        """B."""
        return int(self.explorers.mask.shape[0])


def _stack_side(tables: Sequence[AgentTable]) -> BatchedSide:
    b = len(tables)
    k = max(1, max(len(t) for t in tables))
    packed = np.zeros((b, k, 5))
    mask = np.zeros((b, k), dtype=bool)
    for i, t in enumerate(tables):
        c = len(t)
        packed[i, :c] = t.packed
        mask[i, :c] = True
    return BatchedSide(packed[:, :, 0:2], packed[:, :, 2], packed[:, :, 3], packed[:, :, 4], mask)


def stack(summaries: Sequence[KnowledgeSummary]) -> BatchedSummary:
    """Stack B >= 1 summaries; padded entries are zeros with ``mask`` False."""
    if len(summaries) == 0:
        raise ValueError("stack: at least one summary is required")
    return BatchedSummary(
        _stack_side([s.explorers for s in summaries]),
        _stack_side([s.aliens for s in summaries]),
    )

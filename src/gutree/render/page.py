"""The replay page: one self-contained HTML file per replay (``docs/render.md``).

``write_page([PageTrial, ...], path)`` writes one HTML file that opens from disk with no
network and no server: the page's code (``html/replay.js``), style (``html/replay.css``)
and layout (``html/template.html``) are plain files shipped as package data, copied in
as they are; the trials' data is one container (:mod:`gutree.render.pack`): the scene,
the frames (positions, HP and energy quantised to 16 bits and differenced along the
frames, the states as small integers), the events, the chart's series and every
decision explained (:mod:`gutree.render.explain`). One trial, or two side by side on
one clock.
"""

from __future__ import annotations

import html
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.sim.trace import Trace
from gutree.errors import ConfigError
from gutree.needs.config import NeedsConfig
from gutree.render.explain import EXPLAIN_BUDGET, Explainer, explain_all
from gutree.render.frame import describe_orders
from gutree.render.pack import delta_u16, encode, pack

#: The page's files (package data of ``gutree.render``).
ASSETS = ("template.html", "replay.css", "replay.js")
#: The format name the page checks.
FORMAT = "gutree-replay/1"
#: A page shows one trial or two side by side.
MAX_TRIALS = 2


@dataclass(frozen=True)
class PageTrial:
    """One trial of a page: its trace (with its details: ``trace_trial`` records them),
    its world, a title, the facts shown beside it (e.g. the record row) and how its
    explorer policy decided (``explainer``; None: a policy that decides on no knowledge
    summary, e.g. a baseline)."""

    trace: Trace
    config: ExploreConfig
    title: str
    facts: Mapping[str, Any] = field(default_factory=dict)
    explainer: Explainer | None = None


def check_trace(trace: Trace, name: str = "trace") -> None:
    """A page needs a trace's details (what each decision knew, the states, the hits)."""
    if trace.details is None:
        raise ConfigError(
            f"{name}: holds no decision data (a trace saved before gutree recorded it); "
            "play the trial again (gutree simulate --html, gutree replay --html)"
        )
    if trace.n_frames == 0:
        raise ConfigError(f"{name}: has no frame")


def check_page_path(flag: str, path: Path) -> None:
    """A page's path ends in ``.html``."""
    if path.suffix.lower() not in (".html", ".htm"):
        raise ConfigError(f"{flag}: must end in .html, got {path.name!r}")


def _first_false(alive: np.ndarray, ticks: np.ndarray) -> list[list[int]]:
    """``[tick, index]`` of each agent's first frame dead, by tick."""
    dead = ~alive
    ever = dead.any(axis=0)
    first = dead.argmax(axis=0)
    out = [[int(ticks[first[i]]), int(i)] for i in np.flatnonzero(ever)]
    return sorted(out)


def _needs_events(need: np.ndarray, ticks: np.ndarray) -> list[list[int]]:
    """``[tick, explorer, level]`` each time an explorer's needs level rises."""
    if need.shape[0] < 2:
        return []
    rises = np.argwhere(need[1:] > need[:-1])
    return [[int(ticks[f + 1]), int(i), int(need[f + 1, i])] for f, i in rises]


def _series(trace: Trace) -> np.ndarray:
    """``(F, 5)`` float32 per frame: explorers alive, aliens alive, explorers' HP, aliens'
    HP (sums over the living) and explorers' energy (sum over the living)."""
    n_e = trace.n_explorers
    alive = trace.alive
    hp = np.where(alive, trace.hp, 0.0)
    energy = np.where(alive[:, :n_e], trace.energy[:, :n_e], 0.0)
    return np.column_stack([
        alive[:, :n_e].sum(axis=1), alive[:, n_e:].sum(axis=1), hp[:, :n_e].sum(axis=1),
        hp[:, n_e:].sum(axis=1), energy.sum(axis=1),
    ]).astype(np.float32)  # fmt: skip


def _scene(trace: Trace, config: ExploreConfig) -> dict[str, Any]:
    c = config
    return {
        "map": [float(v) for v in trace.map_size],
        "start": [float(v) for v in trace.start],
        "treasure": [float(v) for v in trace.treasure],
        "circling_radius": float(trace.circling_radius),
        "mountains": np.asarray(trace.mountains, dtype=float).tolist(),
        "alien_zone": [c.alien_zone_x_min, c.alien_zone_x_max, c.alien_zone_margin],
        "explorer_radius": c.explorer_body_radius,
        "alien_radius": c.alien_body_radius,
        "explorer_sensing_range": c.explorer_sensing_range,
        "alien_sensing_range": c.alien_sensing_range,
        "communication_range": c.communication_range,
        "explorer_attack_range": c.explorer_attack_range,
        "alien_attack_range": c.alien_attack_range,
        "initial_hp": c.initial_hp,
        "initial_energy": c.initial_energy,
        "world": c.world,
    }


def _decisions(trial: PageTrial, budget: int) -> tuple[list[dict[str, Any]], list[Any]]:
    """The decision events (tick, the orders in one line, the index of its explanation
    or None) and the explanations."""
    trace, details = trial.trace, trial.trace.details
    assert details is not None
    n_e = trace.n_explorers
    knowledge = details.knowledge
    explainer = trial.explainer
    docs: list[Any] = []
    if explainer is not None and explainer.rule != "sample":
        docs = explain_all(knowledge, explainer, budget)
    events = []
    for d, tick in enumerate(trace.decision_ticks.tolist()):
        k = int(np.searchsorted(trace.ticks, tick, side="right")) - 1
        alive = trace.alive[max(k, 0), :n_e]
        orders = describe_orders(trace.decision_formation[d], trace.decision_target[d],
                                 trace.decision_group[d], alive)  # fmt: skip
        doc = docs[d] if d < len(docs) else None
        state = "explained" if doc is not None else "none"
        if doc is None and d < len(knowledge) and knowledge[d] is not None:
            state = "left out" if explainer is not None and explainer.rule != "sample" else "none"
        events.append({"tick": int(tick), "orders": orders, "explained": state})
    return events, docs


def _explainer(e: Explainer) -> dict[str, Any]:
    """What the page says of how the decisions were made (and the needs config, for
    ``gutree decide --config`` when it is not the default)."""
    return {"info": e.info, "rule": e.rule, "decision_model": e.decision_model,
            "needs": e.needs.to_dict(), "needs_default": e.needs == NeedsConfig()}  # fmt: skip


def _trial(
    trial: PageTrial, prefix: str, budget: int
) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    trace = trial.trace
    check_trace(trace)
    details = trace.details
    assert details is not None
    config = trial.config
    n_e = trace.n_explorers
    map_top = float(max(trace.map_size))
    hp_top = float(max(config.initial_hp, float(trace.hp.max())))
    energy_top = float(max(config.initial_energy, float(trace.energy.max())))
    hits = np.diff(details.attacks, axis=0, prepend=details.attacks[:1])
    arrays: dict[str, np.ndarray] = {
        "ticks": trace.ticks.astype(np.int32),
        "pos": delta_u16(trace.positions, map_top),
        "hp": delta_u16(trace.hp, hp_top),
        "energy": delta_u16(trace.energy, energy_top),
        "alive": trace.alive.astype(np.uint8),
        "formation": trace.formation.astype(np.int8),
        "target": trace.target.astype(np.int16),
        "group": trace.group.astype(np.int8),
        "move": details.move.astype(np.int8),
        "unit": details.unit.astype(np.int16),
        "need": details.need.astype(np.int8),
        "hits": np.clip(hits, 0, 255).astype(np.uint8),
        "series": _series(trace),
    }
    events, docs = _decisions(trial, budget)
    e = trial.explainer
    header = {
        "title": trial.title,
        "facts": dict(trial.facts),
        "scene": _scene(trace, config),
        "n_explorers": n_e,
        "n_aliens": trace.n_aliens,
        "every": trace.every,
        "tops": {"pos": map_top, "hp": hp_top, "energy": energy_top},
        "prefix": prefix,
        "decisions": events,
        "docs": docs,
        "explainer": None if e is None else _explainer(e),
        "events": {
            "kills": _first_false(trace.alive[:, n_e:], trace.ticks),
            "deaths": _first_false(trace.alive[:, :n_e], trace.ticks),
            "needs": _needs_events(details.need, trace.ticks),
            "disengaged": details.disengaged_at,
        },
    }
    return header, {prefix + name: a for name, a in arrays.items()}


def asset(name: str) -> str:
    """The text of one of the page's files (:data:`ASSETS`)."""
    if name not in ASSETS:
        raise ValueError(f"asset: must be one of {ASSETS}, got {name!r}")
    return (resources.files("gutree.render") / "html" / name).read_text(encoding="utf-8")


def page_data(trials: Sequence[PageTrial], budget: int = EXPLAIN_BUDGET) -> bytes:
    """The page's container (:mod:`gutree.render.pack`) before compression."""
    if not 1 <= len(trials) <= MAX_TRIALS:
        raise ValueError(f"trials: a page shows 1 or {MAX_TRIALS} trials, got {len(trials)}")
    headers: list[dict[str, Any]] = []
    arrays: dict[str, np.ndarray] = {}
    for i, trial in enumerate(trials):
        header, named = _trial(trial, f"t{i}.", budget)
        headers.append(header)
        arrays.update(named)
    return pack({"format": FORMAT, "trials": headers}, arrays)


def page_html(trials: Sequence[PageTrial], title: str = "", budget: int = EXPLAIN_BUDGET) -> str:
    """The whole page as one string: the template with its placeholders filled in (one
    pass over the template, so nothing inserted is read as a placeholder)."""
    template = asset("template.html")
    name = title or " | ".join(t.title for t in trials)
    parts = {
        "<!--GUTREE_TITLE-->": html.escape(name),
        "/*GUTREE_CSS*/": asset("replay.css"),
        "/*GUTREE_JS*/": asset("replay.js"),
        "GUTREE_DATA": encode(page_data(trials, budget)),
    }
    for key in parts:
        if template.count(key) != 1:
            raise ValueError(f"template.html: placeholder {key} must appear once")
    pattern = re.compile("|".join(re.escape(k) for k in parts))
    return pattern.sub(lambda m: parts[m.group(0)], template)


def write_page(
    trials: Sequence[PageTrial], path: str | Path, title: str = "", budget: int = EXPLAIN_BUDGET
) -> Path:
    """Write the page to ``path`` (``.html``); return the path."""
    out = Path(path)
    check_page_path("path", out)
    out.write_text(page_html(trials, title, budget), encoding="utf-8")
    return out

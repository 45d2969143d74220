"""Rasterise one Explore-domain frame to a uint8 RGB array (Pillow ``ImageDraw``).

What a frame shows (``docs/render.md``): the map (sand), mountains (brown polygons), the
start (grey square) and the treasure (gold disc with its circling-radius ring); explorers
as blue shapes by formation (Patrol circle, Attack triangle, Defend diamond, Circle ring)
with a shade per group, aliens as red discs, dead agents as grey crosses; a line from
every living explorer to its target (group shade) and from every alien to its target
(light red); an HP bar over every living agent; a caption band with the tick, the
survivors and the decision in force.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray
from PIL import Image, ImageDraw, ImageFont

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.registry.parameters import PARAMETER
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.state import ExploreState

RGB = tuple[int, int, int]
SAND: RGB = (240, 234, 214)
MOUNTAIN: RGB = (139, 110, 80)
MOUNTAIN_EDGE: RGB = (90, 70, 50)
GOLD: RGB = (225, 170, 20)
GREY: RGB = (150, 150, 150)
GROUP_COLOURS: tuple[RGB, ...] = ((30, 80, 200), (0, 150, 190), (110, 60, 200))
GROUP_LINES: tuple[RGB, ...] = ((120, 150, 230), (110, 200, 220), (170, 140, 230))
ALIEN: RGB = (200, 40, 40)
ALIEN_LINE: RGB = (235, 150, 150)
CAPTION_BG: RGB = (30, 30, 30)
CAPTION_FG: RGB = (245, 245, 245)
FORMATION_WORDS = ("patrol", "attack", "defend", "circle")
CAPTION_HEIGHT = 58  # three lines: caption, counts, decision in force


@dataclass(frozen=True)
class Scene:
    """The static part of a picture: map, start, treasure, mountains, team sizes."""

    map_size: NDArray[np.float64]
    start: NDArray[np.float64]
    treasure: NDArray[np.float64]
    circling_radius: float
    mountains: NDArray[np.float64]
    n_explorers: int
    explorer_radius: float = float(PARAMETER["explorer_body_radius"].default)
    alien_radius: float = float(PARAMETER["alien_body_radius"].default)
    initial_hp: float = float(PARAMETER["initial_hp"].default)


@dataclass(frozen=True)
class FrameData:
    """The moving part: one moment of the agents (simulator index order)."""

    tick: int
    positions: NDArray[np.floating]
    hp: NDArray[np.floating]
    alive: NDArray[np.bool_]
    formation: NDArray[np.integer]
    target: NDArray[np.integer]
    group: NDArray[np.integer]
    decision: str = ""


def scene_from_config(config: ExploreConfig) -> Scene:
    """The scene of a config (mountains as the simulator places them)."""
    c = config
    return Scene(
        map_size=np.array([c.map_width, c.map_height]),
        start=np.array([c.start_x, c.start_y]),
        treasure=np.array([c.treasure_x, c.treasure_y]),
        circling_radius=float(c.circling_radius),
        mountains=mountain_polygons(c),
        n_explorers=c.n_explorers,
        explorer_radius=float(c.explorer_body_radius),
        alien_radius=float(c.alien_body_radius),
        initial_hp=float(c.initial_hp),
    )


def describe_orders(
    formation: NDArray[np.integer], target: NDArray[np.integer], group: NDArray[np.integer],
    alive: NDArray[np.bool_],
) -> str:  # fmt: skip
    """One line for the explorers' orders, e.g. ``attack x20, defend x3 | 2 groups -> a3, a7``."""
    live = np.flatnonzero(alive)
    if live.size == 0:
        return "no explorer alive"
    counts = np.bincount(np.clip(formation[live], 0, 3), minlength=4)
    parts = [f"{FORMATION_WORDS[f]} x{int(k)}" for f, k in enumerate(counts) if k]
    targets = []
    for g in np.unique(group[live]):
        tg = target[live][group[live] == g]
        tg = tg[tg >= 0]
        if tg.size:
            targets.append(f"a{int(np.bincount(tg).argmax())}")
    n_groups = np.unique(group[live]).size
    where = f" -> {', '.join(targets)}" if targets else " -> treasure"
    return f"{', '.join(parts)} | {n_groups} group{'s' if n_groups > 1 else ''}{where}"


def frame_from_state(state: ExploreState, decision: str | None = None) -> FrameData:
    """A frame of a live simulator state (the caption describes the orders in force)."""
    s, n_e = state, state.n_explorers
    if decision is None:
        decision = describe_orders(s.formation[:n_e], s.target[:n_e], s.group[:n_e],
                                   s.alive[:n_e])  # fmt: skip
    return FrameData(s.tick, s.pos, s.hp, s.alive, s.formation, s.target, s.group, decision)


@lru_cache(maxsize=4)
def _font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    return ImageFont.load_default(size=size)


def draw_frame(scene: Scene, frame: FrameData, scale: float = 3.0, caption: str = "") -> np.ndarray:
    """Rasterise ``frame`` over ``scene``: a ``(H, W, 3)`` uint8 array (H, W even)."""
    if not scale > 0:
        raise ValueError(f"scale: must be > 0, got {scale}")
    width = round(float(scene.map_size[0]) * scale / 2) * 2
    height = round(float(scene.map_size[1]) * scale / 2) * 2
    img = Image.new("RGB", (width, height + CAPTION_HEIGHT), SAND)
    d = ImageDraw.Draw(img)
    top = CAPTION_HEIGHT

    def xy(p: NDArray[np.floating]) -> tuple[float, float]:
        return float(p[0]) * scale, top + (scene.map_size[1] - float(p[1])) * scale

    for poly in scene.mountains:
        d.polygon([xy(v) for v in poly], fill=MOUNTAIN, outline=MOUNTAIN_EDGE)
    sx, sy = xy(scene.start)
    d.rectangle((sx - 4, sy - 4, sx + 4, sy + 4), outline=GREY, width=2)
    tx, ty = xy(scene.treasure)
    rr = scene.circling_radius * scale
    d.ellipse((tx - rr, ty - rr, tx + rr, ty + rr), outline=GOLD, width=1)
    d.ellipse((tx - 6, ty - 6, tx + 6, ty + 6), fill=GOLD, outline=MOUNTAIN_EDGE)
    _draw_agents(d, scene, frame, xy, scale)
    _draw_caption(d, scene, frame, width, caption)
    return np.asarray(img, dtype=np.uint8)


def _draw_agents(
    d: ImageDraw.ImageDraw, scene: Scene, frame: FrameData,
    xy: Callable[[NDArray[np.floating]], tuple[float, float]], scale: float,
) -> None:  # fmt: skip
    n_e = scene.n_explorers
    pos, alive, tgt = frame.positions, frame.alive, frame.target
    pts = [xy(p) for p in pos]
    for i in np.flatnonzero(alive).tolist():
        t = int(tgt[i])
        j = t + n_e if i < n_e else t
        if t >= 0 and j < len(pts) and alive[j]:
            colour = GROUP_LINES[int(frame.group[i]) % 3] if i < n_e else ALIEN_LINE
            d.line((pts[i], pts[j]), fill=colour, width=1)
    for i, (x, y) in enumerate(pts):
        r = (scene.explorer_radius if i < n_e else scene.alien_radius) * scale * 0.6
        if not alive[i]:
            d.line((x - r / 2, y - r / 2, x + r / 2, y + r / 2), fill=GREY, width=2)
            d.line((x - r / 2, y + r / 2, x + r / 2, y - r / 2), fill=GREY, width=2)
            continue
        if i >= n_e:
            d.ellipse((x - r, y - r, x + r, y + r), fill=ALIEN, outline=(90, 0, 0))
        else:
            c = GROUP_COLOURS[int(frame.group[i]) % 3]
            f = int(frame.formation[i])
            if f == 1:
                d.polygon([(x, y - r), (x - r, y + r * 0.8), (x + r, y + r * 0.8)], fill=c)
            elif f == 2:
                d.polygon([(x, y - r), (x + r, y), (x, y + r), (x - r, y)], fill=c)
            elif f == 3:
                d.ellipse((x - r, y - r, x + r, y + r), outline=GOLD, fill=c, width=2)
            else:
                d.ellipse((x - r, y - r, x + r, y + r), fill=c)
        frac = float(np.clip(frame.hp[i] / scene.initial_hp, 0.0, 1.0))
        bx0, by = x - r, y - r - 4
        d.rectangle((bx0, by - 2, x + r, by), fill=(200, 30, 30))
        if frac > 0:
            d.rectangle((bx0, by - 2, bx0 + 2 * r * frac, by), fill=(30, 180, 40))


def _draw_caption(d: ImageDraw.ImageDraw, scene: Scene, frame: FrameData, width: int,
                  caption: str) -> None:  # fmt: skip
    n_e = scene.n_explorers
    alive = frame.alive
    d.rectangle((0, 0, width, CAPTION_HEIGHT - 1), fill=CAPTION_BG)
    head = (f"tick {frame.tick}   explorers {int(alive[:n_e].sum())}/{n_e}   "
            f"aliens {int(alive[n_e:].sum())}/{len(alive) - n_e}")  # fmt: skip
    font = _font(13)
    # the caption gets a line of its own, so the counts are never pushed off the frame
    d.text((6, 3), caption, fill=CAPTION_FG, font=font)
    d.text((6, 21), head, fill=CAPTION_FG, font=font)
    d.text((6, 39), f"decision: {frame.decision}" if frame.decision else "", fill=GOLD, font=font)


def render_state(
    state: ExploreState, config: ExploreConfig, caption: str = "", scale: float = 3.0
) -> np.ndarray:
    """Rasterise a live simulator state (used by the env's ``render()``)."""
    return draw_frame(scene_from_config(config), frame_from_state(state), scale, caption)


__all__ = [
    "FrameData",
    "Scene",
    "describe_orders",
    "draw_frame",
    "frame_from_state",
    "render_state",
    "scene_from_config",
]

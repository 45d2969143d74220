"""Frames of the Explore domain (``gutree.render.frame``)."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, NearestExplorers, SelfInterestedAliens, Simulator
from gutree.render import FrameData, describe_orders, draw_frame, render_state, scene_from_config
from gutree.render.frame import (
    ALIEN,
    CAPTION_HEIGHT,
    GROUP_COLOURS,
    MOUNTAIN,
    SAND,
)

SCALE = 3.0


def _frame(cfg: ExploreConfig, pos, hp, alive, formation=None, group=None) -> FrameData:  # type: ignore[no-untyped-def]
    n = len(pos)
    return FrameData(
        tick=7,
        positions=np.asarray(pos, dtype=np.float64),
        hp=np.asarray(hp, dtype=np.float64),
        alive=np.asarray(alive, dtype=bool),
        formation=np.asarray(formation if formation is not None else [0] * n),
        target=np.full(n, -1),
        group=np.asarray(group if group is not None else [0] * n),
        decision="attack x1",
    )


def _pixel(img: np.ndarray, cfg: ExploreConfig, x: float, y: float) -> tuple[int, ...]:
    return tuple(int(v) for v in img[CAPTION_HEIGHT + round((cfg.map_height - y) * SCALE),
                                     round(x * SCALE)])  # fmt: skip


def _count(img: np.ndarray, colour: tuple[int, int, int]) -> int:
    return int((img == np.array(colour, dtype=np.uint8)).all(axis=2).sum())


def test_frame_shape_dtype_and_agents_where_they_are() -> None:
    cfg = ExploreConfig(n_explorers=1, n_aliens=1)
    f = _frame(cfg, [[40.0, 30.0], [100.0, 60.0]], [100.0, 100.0], [True, True], group=[1, 0])
    img = draw_frame(scene_from_config(cfg), f, SCALE)
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.shape[0] % 2 == 0 and img.shape[1] % 2 == 0
    assert img.shape[1] == round(cfg.map_width * SCALE / 2) * 2
    assert _pixel(img, cfg, 40.0, 30.0) == GROUP_COLOURS[1]
    assert _pixel(img, cfg, 100.0, 60.0) == ALIEN
    assert _pixel(img, cfg, 70.0, 10.0) == SAND
    assert (img[: CAPTION_HEIGHT // 2] < 60).mean() > 0.8  # dark caption band with text
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 10


def test_dead_agents_are_not_drawn_as_alive() -> None:
    cfg = ExploreConfig(n_explorers=1, n_aliens=1)
    f = _frame(cfg, [[40.0, 30.0], [100.0, 60.0]], [0.0, 0.0], [False, False])
    img = draw_frame(scene_from_config(cfg), f, SCALE)
    assert _count(img, GROUP_COLOURS[0]) == 0 and _count(img, ALIEN) == 0


def test_hp_bar_is_proportional_to_hp() -> None:
    cfg = ExploreConfig(n_explorers=1, n_aliens=1)
    green = (30, 180, 40)
    counts = []
    for hp in (100.0, 50.0):
        f = _frame(cfg, [[40.0, 30.0], [100.0, 60.0]], [hp, 100.0], [True, False])
        counts.append(_count(draw_frame(scene_from_config(cfg), f, SCALE), green))
    assert counts[1] == pytest.approx(counts[0] / 2, rel=0.2)


def test_formations_have_different_shapes() -> None:
    cfg = ExploreConfig(n_explorers=1, n_aliens=1)
    areas = []
    for formation in (0, 1, 2):
        f = _frame(cfg, [[40.0, 30.0], [100.0, 60.0]], [100.0, 100.0], [True, False],
                   formation=[formation, 0])  # fmt: skip
        areas.append(_count(draw_frame(scene_from_config(cfg), f, SCALE), GROUP_COLOURS[0]))
    assert len(set(areas)) == 3 and min(areas) > 0


def test_mountains_drawn_only_when_present() -> None:
    for n_mountains in (0, 2):
        cfg = ExploreConfig(n_mountains=n_mountains)
        sim = Simulator(cfg, NearestExplorers(), SelfInterestedAliens(), 0)
        img = render_state(sim.state, cfg)
        assert (_count(img, MOUNTAIN) > 1000) == (n_mountains > 0)


def test_describe_orders() -> None:
    text = describe_orders(np.array([1, 1, 2, 0]), np.array([3, 3, 5, -1]),
                           np.array([0, 0, 1, 2]), np.array([True, True, True, False]))  # fmt: skip
    assert text == "attack x2, defend x1 | 2 groups -> a3, a5"
    assert describe_orders(np.zeros(2, int), np.full(2, -1), np.zeros(2, int),
                           np.ones(2, bool)) == "patrol x2 | 1 group -> treasure"  # fmt: skip
    assert describe_orders(np.zeros(1, int), np.full(1, -1), np.zeros(1, int),
                           np.zeros(1, bool)) == "no explorer alive"  # fmt: skip


def test_bad_scale() -> None:
    cfg = ExploreConfig()
    sim = Simulator(cfg, NearestExplorers(), SelfInterestedAliens(), 0)
    with pytest.raises(ValueError, match="scale"):
        render_state(sim.state, cfg, scale=0.0)

"""Figures are saved cut to what is drawn, in two draws, the same box for PNG and SVG."""

from __future__ import annotations

import io
import re
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

from gutree.experiments.figure_save import (
    MARGIN_INCHES,
    PAD_INCHES,
    PNG_DPI,
    padded_extent,
    save_figure,
)
from gutree.experiments.figures import _pyplot

PAD = round(PAD_INCHES * PNG_DPI)


def _figure(title: str = "a title wider than the axes, wider than the figure itself") -> Any:
    _pyplot()  # the SVG ids' salt, as the report's figures have it
    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.boxplot([[1.0, 2.0, 3.0], [2.0, 4.0]], tick_labels=["a label far too long", "b\nn=2"])
    ax.tick_params(axis="x", labelrotation=45)
    fig.suptitle(title)
    return fig


def _pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))


def _ink(rgba: np.ndarray) -> tuple[int, int, int, int]:
    """(top, bottom, left, right) of the pixels that differ from the corner's."""
    drawn = (rgba != rgba[0, 0]).any(axis=2)
    rows, cols = np.flatnonzero(drawn.any(axis=1)), np.flatnonzero(drawn.any(axis=0))
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


def _tight_png(fig: Any) -> bytes:
    """matplotlib's own ``bbox_inches="tight", pad_inches=0.1`` PNG of ``fig``."""
    out = io.BytesIO()
    fig.savefig(out, format="png", dpi=PNG_DPI, bbox_inches="tight", pad_inches=PAD_INCHES)
    return out.getvalue()


def _svg_size_inches(svg: str) -> tuple[float, float]:
    found = re.search(r'width="([0-9.]+)pt" height="([0-9.]+)pt"', svg)
    assert found is not None
    return float(found.group(1)) / 72.0, float(found.group(2)) / 72.0


def _assert_cut_to_what_is_drawn(fig: Any, png: bytes, measured: bool = True) -> None:
    """The PNG holds all that matplotlib's tight PNG holds (same drawn extent, to a
    pixel of antialiasing) and a blank border: nothing is clipped. ``measured``: the
    box was measured on the pixels, so the border is the padding exactly (the tight
    box is measured on the texts' extents, a pixel of antialiasing may reach beyond)."""
    ours, tight = _pixels(png), _pixels(_tight_png(fig))
    top, bottom, left, right = _ink(ours)
    border = (top, left, ours.shape[0] - bottom, ours.shape[1] - right)
    if measured:
        assert border == (PAD, PAD, PAD, PAD)
    else:
        assert min(border) >= PAD - 2
    t_top, t_bottom, t_left, t_right = _ink(tight)
    assert abs((bottom - top) - (t_bottom - t_top)) <= 2
    assert abs((right - left) - (t_right - t_left)) <= 2


def _count_draws(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    calls: list[int] = []
    draw = Figure.draw

    def counted(self: Figure, renderer: Any) -> None:
        calls.append(1)
        draw(self, renderer)

    monkeypatch.setattr(Figure, "draw", counted)
    return calls


def test_the_long_labels_widen_the_saved_figure(tmp_path: Path) -> None:
    """Cut to what is drawn, not to the 3 x 2 in canvas: the rotated label and the title
    stick out of it, so the PNG is wider than 3 in; nothing is clipped."""
    fig = _figure()
    assert fig.get_dpi() == 100.0
    png, svg = save_figure(fig, tmp_path, "ours")
    assert fig.get_dpi() == 100.0  # drawn at the PNG's dpi, then restored
    assert (png.name, svg.name) == ("ours.png", "ours.svg")
    assert _pixels(png.read_bytes()).shape[1] > 3.0 * PNG_DPI
    _assert_cut_to_what_is_drawn(fig, png.read_bytes())
    plt.close(fig)
    assert svg.read_text().lstrip().startswith("<?xml")


def test_png_and_svg_cover_the_same_box(tmp_path: Path) -> None:
    fig = _figure()
    png, svg = save_figure(fig, tmp_path, "ours")
    plt.close(fig)
    rows, cols, _ = _pixels(png.read_bytes()).shape
    width, height = _svg_size_inches(svg.read_text())
    assert width == pytest.approx(cols / PNG_DPI, abs=1e-5)
    assert height == pytest.approx(rows / PNG_DPI, abs=1e-5)


def test_drawn_twice_not_three_times(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """One draw for the PNG (it measures the box too), one for the SVG."""
    fig = _figure()
    calls = _count_draws(monkeypatch)
    save_figure(fig, tmp_path, "ours")
    plt.close(fig)
    assert len(calls) == 2


def test_the_same_bytes_twice(tmp_path: Path) -> None:
    saved = []
    for name in ("one", "two"):
        fig = _figure()
        saved.append([p.read_bytes() for p in save_figure(fig, tmp_path, name)])
        plt.close(fig)
    assert saved[0] == saved[1]


def test_a_title_beyond_the_margin_is_not_clipped(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A title sticking out further than the render's margin reaches the render's edge:
    the box is measured as ``"tight"`` does (one draw more) and nothing is cut off."""
    fig = _figure("a title " * 40)
    calls = _count_draws(monkeypatch)
    png, svg = save_figure(fig, tmp_path, "wide")
    assert len(calls) == 4  # the render, the tight box, the PNG again, the SVG
    monkeypatch.undo()
    cols = _pixels(png.read_bytes()).shape[1]
    assert cols > (3.0 + 2 * MARGIN_INCHES) * PNG_DPI
    _assert_cut_to_what_is_drawn(fig, png.read_bytes(), measured=False)
    assert _svg_size_inches(svg.read_text())[0] == pytest.approx(cols / PNG_DPI, abs=0.02)
    plt.close(fig)


def test_padded_extent() -> None:
    blank = np.full((40, 50, 4), 255, dtype=np.uint8)
    assert padded_extent(blank, 3) is None  # nothing drawn
    drawn = blank.copy()
    drawn[10:20, 15:30] = (0, 0, 0, 255)
    assert padded_extent(drawn, 3) == (7, 23, 12, 33)
    assert padded_extent(drawn, 10) == (0, 30, 5, 40)
    assert padded_extent(drawn, 11) is None  # the padding would leave the render
    assert padded_extent(drawn, 0) == (10, 20, 15, 30)
    drawn[25, 49] = (10, 10, 10, 255)  # a pixel at the edge: the drawing may go on beyond
    assert padded_extent(drawn, 0) is None
    drawn[25, 49] = (255, 255, 255, 255)
    drawn[0, 20] = (10, 10, 10, 255)
    assert padded_extent(drawn, 0) is None

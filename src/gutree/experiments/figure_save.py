"""A figure saved as PNG and SVG, cut to what is drawn, in two draws.

``bbox_inches="tight"`` lays a figure out once to measure its extent, then draws it for
the file: three draws for a PNG and an SVG of the same box. Here the PNG's own draw is
the measure: the figure is drawn once, at :data:`PNG_DPI`, on a canvas reaching
:data:`MARGIN_INCHES` beyond each of its edges (what sticks out of the figure, a rotated
label or a wide title, is drawn too); the pixels that differ from the background are
what is drawn, that box padded :data:`PAD_INCHES` (as ``pad_inches`` pads the tight box)
is cut out of the render for the PNG and given, in inches, to the SVG's savefig (its one
draw). Both files cover the same box, whole pixels of the PNG.

If the drawing reaches the canvas's edge (within the padding), something may stick out
further than the margin: the box is then measured as ``"tight"`` measures it
(:func:`tight_box`, one more draw) and the PNG drawn again for it, so no label is ever
clipped. Nothing varies from run to run: no software or date in the files, SVG ids
salted (``svg.hashsalt``, set where pyplot is loaded).
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

#: Resolution of the PNG figures.
PNG_DPI = 110
#: Blank space kept around what is drawn (savefig's default ``pad_inches``).
PAD_INCHES = 0.1
#: How far beyond the figure's edges its one PNG render reaches: our figures' labels and
#: titles stick out by 0.4 in at most (measured on the paper's figures).
MARGIN_INCHES = 1.0
#: The PNG's text chunks: none (``None`` drops matplotlib's ``Software``, its version).
PNG_METADATA: dict[str, Any] = {"Software": None}


def save_figure(fig: Any, out_dir: Path, name: str) -> list[Path]:
    """``out_dir/name.png`` and ``out_dir/name.svg``, cut to what is drawn, padded
    :data:`PAD_INCHES` (module docstring); return their paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    png, svg = out_dir / f"{name}.png", out_dir / f"{name}.svg"
    box = write_png(fig, png, PNG_DPI)
    fig.savefig(svg, metadata={"Date": None}, bbox_inches=box)
    return [png, svg]


def write_png(fig: Any, path: Path, dpi: float) -> Any:
    """Draw ``fig`` once at ``dpi``, write the PNG cut to its drawn extent, and return
    that box (a matplotlib ``Bbox``, inches); the tight box's path where the drawing
    reaches the render's edge."""
    from matplotlib.image import imsave
    from matplotlib.transforms import Bbox

    width, height = fig.get_size_inches()
    canvas = Bbox.from_extents(-MARGIN_INCHES, -MARGIN_INCHES,
                               width + MARGIN_INCHES, height + MARGIN_INCHES)  # fmt: skip
    raw = io.BytesIO()
    fig.savefig(raw, format="rgba", dpi=dpi, bbox_inches=canvas)
    # the render's size as matplotlib sizes a canvas (FigureCanvasBase.get_width_height)
    rows, cols = (int(size * dpi + 1e-8) for size in (canvas.height, canvas.width))
    data = np.frombuffer(raw.getvalue(), dtype=np.uint8)
    cut = None
    if data.size == rows * cols * 4:
        rgba = data.reshape(rows, cols, 4)
        cut = padded_extent(rgba, round(PAD_INCHES * dpi))
    if cut is None:
        box = tight_box(fig, dpi)
        fig.savefig(path, dpi=dpi, metadata=PNG_METADATA, bbox_inches=box)
        return box
    top, bottom, left, right = cut
    pixels = np.ascontiguousarray(rgba[top:bottom, left:right])
    imsave(path, pixels, format="png", origin="upper", dpi=dpi, metadata=PNG_METADATA)
    # pixel (row, column) -> inches: columns from the canvas's left, rows from its top
    return Bbox.from_extents(canvas.x0 + left / dpi, canvas.y0 + (rows - bottom) / dpi,
                             canvas.x0 + right / dpi, canvas.y0 + (rows - top) / dpi)  # fmt: skip


def padded_extent(rgba: NDArray[np.uint8], pad: int) -> tuple[int, int, int, int] | None:
    """``(top, bottom, left, right)``, the rows and columns (ends excluded) of the pixels
    of ``rgba (H, W, 4)`` that differ from its corner's (the background), ``pad`` more on
    each side; None if nothing is drawn, or the drawing touches the image's edge (it
    may go on beyond), or the padded box does not fit in the image."""
    pixels = rgba.view(np.uint32)[..., 0]
    drawn = pixels != pixels[0, 0]
    rows, cols = np.flatnonzero(drawn.any(axis=1)), np.flatnonzero(drawn.any(axis=0))
    if rows.size == 0 or 0 in (rows[0], cols[0]):
        return None
    if rows[-1] == drawn.shape[0] - 1 or cols[-1] == drawn.shape[1] - 1:
        return None
    top, bottom = int(rows[0]) - pad, int(rows[-1]) + 1 + pad
    left, right = int(cols[0]) - pad, int(cols[-1]) + 1 + pad
    if top < 0 or left < 0 or bottom > drawn.shape[0] or right > drawn.shape[1]:
        return None
    return top, bottom, left, right


def tight_box(fig: Any, dpi: float) -> Any:
    """The figure's drawn extent in inches at ``dpi``, padded :data:`PAD_INCHES` (what
    savefig's ``bbox_inches="tight"`` computes), from one layout pass."""
    own = fig.get_dpi()
    fig.set_dpi(dpi)
    try:
        fig.draw_without_rendering()
        return fig.get_tightbbox(fig.canvas.get_renderer()).padded(PAD_INCHES)
    finally:
        fig.set_dpi(own)

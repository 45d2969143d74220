"""Figures are saved cut to their drawn extent, measured once for both files."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt

from gutree.experiments.figures import PNG_DPI, _save


def _figure() -> object:
    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.boxplot([[1.0, 2.0, 3.0], [2.0, 4.0]], tick_labels=["a label far too long", "b\nn=2"])
    ax.tick_params(axis="x", labelrotation=45)
    fig.suptitle("a title wider than the axes, wider than the figure itself")
    return fig


def test_png_is_what_a_tight_savefig_writes(tmp_path: Path) -> None:
    """The same bytes as matplotlib's own ``bbox_inches="tight", pad_inches=0.1``: the
    box measured once is the box ``"tight"`` measures for the PNG."""
    fig = _figure()
    _save(fig, tmp_path, "ours")
    fig.savefig(tmp_path / "tight.png", dpi=PNG_DPI, metadata={"Software": None},
                bbox_inches="tight", pad_inches=0.1)  # fmt: skip
    plt.close(fig)  # type: ignore[arg-type]
    assert (tmp_path / "ours.png").read_bytes() == (tmp_path / "tight.png").read_bytes()


def test_the_long_labels_widen_the_saved_figure(tmp_path: Path) -> None:
    """Cut to what is drawn, not to the 3 x 2 in canvas: the rotated label and the title
    stick out of it, so the PNG is wider than 3 in."""
    fig = _figure()
    assert fig.get_dpi() == 100.0  # type: ignore[attr-defined]
    _save(fig, tmp_path, "ours")
    assert fig.get_dpi() == 100.0  # type: ignore[attr-defined]  # measured, then restored
    plt.close(fig)  # type: ignore[arg-type]
    png = (tmp_path / "ours.png").read_bytes()
    width = int.from_bytes(png[16:20], "big")
    assert width > 3.0 * PNG_DPI
    assert (tmp_path / "ours.svg").read_text().lstrip().startswith("<?xml")

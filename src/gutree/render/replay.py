"""Replays: a :class:`~gutree.domain.explore.sim.trace.Trace` animated as a GIF or an MP4.

GIF through Pillow (``save_all=True``); MP4 through ``imageio`` with the
``imageio-ffmpeg`` plugin when both are installed, else
:class:`~gutree.errors.BackendUnavailableError` naming the missing package.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
from PIL import Image

from gutree.domain.explore.sim.trace import Trace
from gutree.errors import BackendUnavailableError
from gutree.render import frame as frame_module
from gutree.render.frame import FrameData, Scene, describe_orders, draw_frame

REPLAY_SUFFIXES = (".gif", ".mp4")


def scene_from_trace(trace: Trace) -> Scene:
    """The static scene a trace records (body radii and initial HP: config defaults)."""
    hp0 = float(trace.hp[0].max()) if trace.n_frames else Scene.initial_hp
    return Scene(
        map_size=np.asarray(trace.map_size, dtype=np.float64),
        start=np.asarray(trace.start, dtype=np.float64),
        treasure=np.asarray(trace.treasure, dtype=np.float64),
        circling_radius=float(trace.circling_radius),
        mountains=np.asarray(trace.mountains, dtype=np.float64),
        n_explorers=trace.n_explorers,
        initial_hp=hp0 if hp0 > 0 else Scene.initial_hp,
    )


def trace_frame(trace: Trace, k: int) -> FrameData:
    """Frame ``k`` of a trace; its caption is the explorers' decision in force then."""
    if not 0 <= k < trace.n_frames:
        raise ValueError(f"k: must be in [0, {trace.n_frames - 1}], got {k}")
    tick = int(trace.ticks[k])
    n_e = trace.n_explorers
    alive = trace.alive[k]
    d = int(np.searchsorted(trace.decision_ticks, tick, side="right")) - 1
    if d >= 0:
        text = describe_orders(trace.decision_formation[d], trace.decision_target[d],
                               trace.decision_group[d], alive[:n_e])  # fmt: skip
        text = f"@{int(trace.decision_ticks[d])} (#{d + 1}) {text}"
    else:
        text = "none yet: patrol towards the treasure"
    return FrameData(tick, trace.positions[k], trace.hp[k], alive, trace.formation[k],
                     trace.target[k], trace.group[k], text)  # fmt: skip


def frame_indices(n_frames: int, max_frames: int) -> np.ndarray:
    """At most ``max_frames`` evenly spread frame indices, first and last included."""
    if max_frames < 2:
        raise ValueError(f"max_frames: must be >= 2, got {max_frames}")
    if n_frames <= max_frames:
        return np.arange(n_frames)
    return np.unique(np.linspace(0, n_frames - 1, max_frames).round().astype(np.int64))


def render_frames(trace: Trace, max_frames: int = 300, scale: float = 3.0,
                  caption: str = "") -> list[np.ndarray]:  # fmt: skip
    """The replay's frames as ``(H, W, 3)`` uint8 arrays."""
    scene = scene_from_trace(trace)
    return [draw_frame(scene, trace_frame(trace, int(k)), scale, caption)
            for k in frame_indices(trace.n_frames, max_frames)]  # fmt: skip


def render_replay(
    trace: Trace,
    path: str | Path,
    fps: float = 12.0,
    max_frames: int = 300,
    scale: float = 3.0,
    caption: str = "",
) -> Path:
    """Write ``trace`` as an animated ``.gif`` or ``.mp4`` at ``path``; return the path.

    Long trials are subsampled evenly to ``max_frames`` frames (first and last kept).

    Raises
    ------
    ValueError
        A suffix other than ``.gif`` / ``.mp4``, an empty trace, or ``fps <= 0``.
    BackendUnavailableError
        ``.mp4`` without ``imageio`` and ``imageio-ffmpeg``.
    """
    out = Path(path)
    suffix = out.suffix.lower()
    if suffix not in REPLAY_SUFFIXES:
        raise ValueError(f"path: must end in .gif or .mp4, got {out.name!r}")
    if not fps > 0:
        raise ValueError(f"fps: must be > 0, got {fps}")
    if trace.n_frames == 0:
        raise ValueError("trace: has no frame to render")
    if suffix == ".mp4":
        require_ffmpeg()
    frames = render_frames(trace, max_frames, scale, caption)
    if suffix == ".gif":
        _write_gif(frames, out, fps)
    else:
        _write_mp4(frames, out, fps)
    return out


def _palette(frames: list[np.ndarray]) -> Image.Image:
    """One palette for the whole GIF: the first, middle and last frames plus every
    colour of :mod:`gutree.render.frame` (agents that appear late keep their colour)."""
    swatch = np.array([c for c in vars(frame_module).values() if _is_rgb(c)], dtype=np.uint8)
    strip = np.zeros((1, frames[0].shape[1], 3), dtype=np.uint8)
    strip[0, : swatch.shape[0]] = swatch
    sample = np.concatenate([frames[0], frames[len(frames) // 2], frames[-1], strip], axis=0)
    return Image.fromarray(sample).quantize(colors=96, dither=Image.Dither.NONE)


def _is_rgb(value: object) -> bool:
    return isinstance(value, tuple) and len(value) == 3 and all(isinstance(v, int) for v in value)


def _write_gif(frames: list[np.ndarray], path: Path, fps: float) -> None:
    pal = _palette(frames)
    images = [Image.fromarray(f).quantize(palette=pal, dither=Image.Dither.NONE) for f in frames]
    images[0].save(path, save_all=True, append_images=images[1:],
                   duration=max(20, round(1000.0 / fps)), loop=0)  # fmt: skip


def require_ffmpeg() -> None:
    """Raise `BackendUnavailableError` unless the MP4 writer (imageio-ffmpeg) is installed."""
    for module, package in (("imageio", "imageio"), ("imageio_ffmpeg", "imageio-ffmpeg")):
        if importlib.util.find_spec(module) is None:
            raise BackendUnavailableError(
                f"MP4 replays need the package {package!r} (the extra gutree[video]: "
                f"pip install imageio imageio-ffmpeg); write a .gif instead"
            )


def _write_mp4(frames: list[np.ndarray], path: Path, fps: float) -> None:
    import imageio.v2 as imageio  # optional backend, checked by require_ffmpeg

    with imageio.get_writer(str(path), fps=fps, format="FFMPEG", macro_block_size=2) as w:
        for f in frames:
            w.append_data(f)  # type: ignore[attr-defined]


__all__ = [
    "REPLAY_SUFFIXES",
    "frame_indices",
    "render_frames",
    "render_replay",
    "scene_from_trace",
    "trace_frame",
]

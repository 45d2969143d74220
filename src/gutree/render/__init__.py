"""Frames and replays of the Explore domain (``docs/render.md``).

:func:`draw_frame` / :func:`render_state` rasterise one moment to a uint8 RGB array;
:func:`render_replay` animates a :class:`~gutree.domain.explore.trace.Trace` as a GIF (or
an MP4 with ``imageio-ffmpeg``); :func:`render_spec` plays an experiment trial and writes
its replay (``gutree simulate --render``).
"""

from gutree.render.frame import (
    FrameData,
    Scene,
    describe_orders,
    draw_frame,
    frame_from_state,
    render_state,
    scene_from_config,
)
from gutree.render.replay import render_frames, render_replay, scene_from_trace, trace_frame


def render_spec(*args: object, **kwargs: object) -> object:
    """:func:`gutree.render.spec.render_spec` (imported lazily: it needs the experiments)."""
    from gutree.render.spec import render_spec as _render_spec

    return _render_spec(*args, **kwargs)  # type: ignore[arg-type]


__all__ = [
    "FrameData",
    "Scene",
    "describe_orders",
    "draw_frame",
    "frame_from_state",
    "render_frames",
    "render_replay",
    "render_spec",
    "render_state",
    "scene_from_config",
    "scene_from_trace",
    "trace_frame",
]

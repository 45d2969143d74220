"""Frames and replays of the Explore domain (``docs/render.md``).

:func:`draw_frame` / :func:`render_state` rasterise one moment to a uint8 RGB array;
:func:`render_replay` animates a :class:`~gutree.domain.explore.sim.trace.Trace` as a GIF (or
an MP4 with ``imageio-ffmpeg``). ``gutree simulate --render`` plays an experiment
trial with a trace through ``gutree.experiments.replay``.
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

__all__ = [
    "FrameData",
    "Scene",
    "describe_orders",
    "draw_frame",
    "frame_from_state",
    "render_frames",
    "render_replay",
    "render_state",
    "scene_from_config",
    "scene_from_trace",
    "trace_frame",
]

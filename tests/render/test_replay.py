"""Replays (``gutree.render.replay``) and the ``simulate --render`` entry point."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from gutree.domain.explore import (
    ExploreConfig,
    NearestExplorers,
    SelfInterestedAliens,
    Trace,
    trace_trial,
)
from gutree.errors import BackendUnavailableError
from gutree.render import render_replay, trace_frame
from gutree.render.replay import frame_indices

CFG = ExploreConfig(n_explorers=5, n_aliens=5, n_mountains=2)


@pytest.fixture(scope="module")
def trace() -> Trace:
    _, tr = trace_trial(CFG, NearestExplorers(), SelfInterestedAliens(), 3, trace_every=100)
    return tr


def test_gif_has_the_frames_and_they_show_the_game(trace: Trace, tmp_path: Path) -> None:
    path = render_replay(trace, tmp_path / "replay.gif", fps=10, max_frames=25)
    with Image.open(path) as im:
        assert im.n_frames == min(25, trace.n_frames)
        assert im.info["duration"] == 100
        im.seek(0)
        first = np.asarray(im.convert("RGB"))
        im.seek(im.n_frames - 1)
        last = np.asarray(im.convert("RGB"))
    assert first.shape[2] == 3 and len(np.unique(first.reshape(-1, 3), axis=0)) > 5
    assert not np.array_equal(first, last)


def test_caption_follows_the_decisions(trace: Trace) -> None:
    assert trace.decision_ticks.size > 0
    d0 = int(trace.decision_ticks[0])
    before = [k for k in range(trace.n_frames) if trace.ticks[k] < d0]
    after = [k for k in range(trace.n_frames) if trace.ticks[k] >= d0]
    assert "none yet" in trace_frame(trace, before[0]).decision
    assert trace_frame(trace, after[0]).decision.startswith(f"@{d0} (#1) ")
    with pytest.raises(ValueError, match="k: must be in"):
        trace_frame(trace, trace.n_frames)


def test_frame_indices() -> None:
    idx = frame_indices(1000, 50)
    assert idx[0] == 0 and idx[-1] == 999 and len(idx) <= 50
    assert np.all(np.diff(idx) > 0)
    assert np.array_equal(frame_indices(7, 50), np.arange(7))
    with pytest.raises(ValueError, match="max_frames"):
        frame_indices(10, 1)


def test_bad_paths(trace: Trace, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"\.gif or \.mp4"):
        render_replay(trace, tmp_path / "replay.avi")
    with pytest.raises(ValueError, match="fps"):
        render_replay(trace, tmp_path / "replay.gif", fps=0)


def test_mp4_replay(trace: Trace, tmp_path: Path) -> None:
    import imageio.v2 as imageio  # the test extra installs gutree[video]

    path = render_replay(trace, tmp_path / "replay.mp4", max_frames=5)
    with imageio.get_reader(str(path), format="FFMPEG") as reader:
        frames = [np.asarray(f) for f in reader]
    assert len(frames) == 5
    assert frames[2].std() > 0  # not a blank frame


def test_mp4_without_ffmpeg_names_the_package(
    trace: Trace, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real = importlib.util.find_spec

    def find_spec(name: str, *args: object) -> object:
        return None if name == "imageio_ffmpeg" else real(name, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(importlib.util, "find_spec", find_spec)
    with pytest.raises(BackendUnavailableError, match=r"imageio-ffmpeg.*gutree\[video\]"):
        render_replay(trace, tmp_path / "replay.mp4", max_frames=5)

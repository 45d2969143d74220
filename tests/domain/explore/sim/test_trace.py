"""The trace: shapes, decisions, save / load round trip."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gutree.domain.explore import (
    ExploreConfig,
    NearestExplorers,
    SelfInterestedAliens,
    Trace,
    trace_trial,
)


def test_trace_shapes_and_round_trip(tmp_path: Path) -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 6, "n_aliens": 4, "n_mountains": 2})
    result, trace = trace_trial(cfg, NearestExplorers(), SelfInterestedAliens(), 2, 50)
    n = 10
    assert trace.positions.shape == (trace.n_frames, n, 2)
    assert trace.ticks[0] == 0 and trace.ticks[-1] == result.steps
    assert (np.diff(trace.ticks) > 0).all() and (np.diff(trace.ticks) <= 50).all()
    assert trace.decision_ticks.shape[0] == result.decisions
    assert trace.decision_target.shape == (result.decisions, 6)
    assert trace.mountains.shape == (2, cfg.mountain_sides, 2)
    trace.save(tmp_path / "t.npz")
    back = Trace.load(tmp_path / "t.npz")
    assert back.n_frames == trace.n_frames and back.every == 50
    assert np.array_equal(back.positions, trace.positions)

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


def test_frames_are_rows_copied_into_arrays_that_grow() -> None:
    """A frame's values are copied (a later change of the state does not reach them) and
    cast as ``astype`` casts; past the first arrays' rows they grow; no frame: empty."""
    from gutree.domain.explore.sim.trace import _Rows

    rows = _Rows((np.int64, np.float32, np.int8))
    assert rows.column(1, (3,)).shape == (0, 3) and rows.column(1, (3,)).dtype == np.float32
    rng = np.random.default_rng(0)
    made = []
    for tick in range(150):  # beyond the first arrays' 64 rows, twice
        state = rng.normal(size=3) * 1e3, rng.integers(-100, 100, size=2)
        rows.append(tick, *state)
        made.append((tick, state[0].astype(np.float32), state[1].astype(np.int8)))
        state[0][:] = 0.0  # the state moves on
    assert rows.n == 150 and int(rows.last(0)) == 149
    for i, dtype in enumerate((np.int64, np.float32, np.int8)):
        column = rows.column(i, np.shape(made[0][i]))
        assert column.dtype == dtype and column.flags.c_contiguous
        assert np.array_equal(column, np.stack([np.asarray(m[i], dtype=dtype) for m in made]))

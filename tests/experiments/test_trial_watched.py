"""A watched trial (progress lines for long trials) plays the same trial, bit for bit."""

from __future__ import annotations

import json

import pytest

from gutree.domain.explore import Simulator
from gutree.experiments.spec import Cell, make_spec
from gutree.experiments.trial import run_trial_record, run_trial_watched


def test_a_watched_trial_gives_the_same_record_and_reports_its_progress() -> None:
    spec = make_spec(Cell("t", 20, 30, "gut-fc", "self", "complete", 2), 0, 11)
    seen: list[tuple[int, float]] = []

    def look(sim: Simulator, elapsed: float) -> None:
        assert not sim.done
        seen.append((sim.tick, elapsed))

    watched = run_trial_watched(spec, 0.0, look)  # every chunk of ticks is looked at
    assert watched == run_trial_record(spec)
    assert len(seen) >= 2
    ticks = [t for t, _ in seen]
    assert ticks == sorted(ticks) and ticks[-1] < watched["steps"]
    assert all(e >= 0.0 for _, e in seen)


def test_simulate_prints_progress_lines_for_a_long_trial(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from gutree.cli import simulate
    from helpers.cli import run_cli

    monkeypatch.delenv("GUTREE_TRIAL_FN", raising=False)
    monkeypatch.setattr(simulate, "PROGRESS_EVERY", 0.0)  # every chunk counts as long
    code, out, err = run_cli(["simulate", "--explorers", "20", "--aliens", "30", "--json"], capsys)
    assert code == 0, err
    lines = [line for line in err.splitlines() if line.startswith("simulate: tick ")]
    assert lines and all("explorers alive" in line and "aliens alive" in line for line in lines)
    record = json.loads(out)
    spec = make_spec(Cell("simulate", 20, 30, "gut-fc", "self", "complete", 0), 0, 0)
    assert record == run_trial_record(spec)

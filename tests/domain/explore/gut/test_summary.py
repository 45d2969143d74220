"""KnowledgeSummary: JSON format, validation messages, batching with masks."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gutree.domain.explore.gut.summary import (
    KnowledgeSummary,
    dump_summaries,
    load_summaries,
    stack,
)

EXAMPLE = Path(__file__).resolve().parents[4] / "examples" / "summary.json"


def _agent(i: int, x: float = 0.0, **kw: float) -> dict[str, float]:
    return {"id": i, "x": x, "y": 0.0, "hp": 100.0, "energy": 100.0, **kw}


def test_example_loads() -> None:
    (s,) = load_summaries(EXAMPLE)
    assert s.n == 5 and s.m == 3 and s.self_id == 0
    assert s.aliens.attack_cost.tolist() == [0.03] * 3


def test_round_trip_through_a_file(tmp_path: Path) -> None:
    (s,) = load_summaries(EXAMPLE)
    path = tmp_path / "s.json"
    dump_summaries([s, s], path)
    again = load_summaries(path)
    assert len(again) == 2 and again[1].to_dict() == s.to_dict()


def test_defaults_for_attack_cost_and_no_aliens() -> None:
    s = KnowledgeSummary.from_dict({"explorers": [_agent(0)]})
    assert s.m == 0 and s.explorers.attack_cost.tolist() == [0.01]


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"aliens": []}, r"summary.explorers: missing"),
        ({"explorers": []}, r"at least one explorer is required"),
        ({"explorers": [_agent(0)], "alien": []}, r"summary: unknown key\(s\) \['alien'\]"),
        (
            {"explorers": [{"id": 0, "x": 0, "y": 0, "hp": 1}]},
            r"summary.explorers\[0\]: missing key\(s\) \['energy'\]",
        ),
        ({"explorers": [_agent(0, hp=-1.0)]}, r"summary.explorers.hp: must be finite and >= 0"),
        ({"explorers": [_agent(0), _agent(0)]}, r"summary.explorers.id: ids must be unique"),
        ({"explorers": [_agent(0, x="a")]}, r"summary.explorers\[0\].x: must be a finite number"),  # type: ignore[arg-type]
        ({"explorers": [_agent(0)], "format": "v2"}, r"summary.format: expected"),
        ({"explorers": [_agent(0)], "self_id": 3}, r"summary.self_id: 3 is not among"),
    ],
)
def test_bad_input_names_the_field(data: dict[str, object], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        KnowledgeSummary.from_dict(data)


def test_bad_json_file(tmp_path: Path) -> None:
    p = tmp_path / "bad.json"
    p.write_text("{not json")
    with pytest.raises(ValueError, match="not valid JSON"):
        load_summaries(p)


def test_stack_pads_and_masks() -> None:
    a = KnowledgeSummary.from_dict(
        {"explorers": [_agent(0), _agent(1, 2.0)], "aliens": [_agent(5)]}
    )
    b = KnowledgeSummary.from_dict({"explorers": [_agent(3, 7.0)]})
    batch = stack([a, b])
    assert batch.batch_size == 2
    assert batch.explorers.mask.tolist() == [[True, True], [True, False]]
    assert batch.aliens.mask.tolist() == [[True], [False]]
    assert batch.explorers.xy[1, 0, 0] == 7.0 and batch.explorers.energy[1, 1] == 0.0
    np.testing.assert_array_equal(batch.explorers.count, [2, 1])
    json.dumps(a.to_dict())

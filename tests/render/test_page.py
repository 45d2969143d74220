"""The replay page's data (no browser): the container, the explanations and their budget,
the trace's details, and the page of a 25v25 GUT (FC) trial (at most 5 MB, every decision
explained with the choice the policy made)."""

from __future__ import annotations

import dataclasses
import itertools
import re
from pathlib import Path

import numpy as np
import pytest

from gutree.cli.simulate import simulate_spec
from gutree.domain.explore import Trace
from gutree.domain.explore.codes import ATTACK, DEFEND
from gutree.domain.explore.contract import DecisionKnowledge
from gutree.domain.explore.gut.summary import summaries_from_knowledge
from gutree.errors import ConfigError
from gutree.experiments.replay import Traced, page_trial, traced_trial, write_html
from gutree.render.explain import chosen, knowledge_rows
from gutree.render.pack import Q_LEVELS, decode, delta_u16, encode, pack, undelta_u16, unpack
from gutree.render.page import ASSETS, asset, check_trace, page_data

#: The page budget of a 25v25 trial (issue: "a 25v25 trial is at most 5 MB").
MAX_BYTES_25 = 5_000_000


@pytest.fixture(scope="module")
def small() -> Traced:
    return traced_trial(simulate_spec(8, 8, "gut-nc", "self", "complete", 0, 3))  # type: ignore[arg-type]


def test_the_container_round_trips_every_dtype() -> None:
    rng = np.random.default_rng(0)
    arrays = {
        "u8": rng.integers(0, 255, (3, 5)).astype(np.uint8),
        "i8": rng.integers(-100, 100, 7).astype(np.int8),
        "i16": rng.integers(-3000, 3000, (2, 3, 2)).astype(np.int16),
        "i32": rng.integers(-(10**6), 10**6, 9).astype(np.int32),
        "f32": rng.random((4, 5)).astype(np.float32),
        "f64": rng.random(3),
        "empty": np.zeros((0, 4), np.uint8),
    }
    data = pack({"a": [1, "x"]}, arrays)
    header, back = unpack(data)
    assert header == {"a": [1, "x"]}
    for name, a in arrays.items():
        assert back[name].dtype == a.dtype and np.array_equal(back[name], a), name
    assert decode(encode(data)) == data
    assert encode(data) == encode(data)  # no time stamp: the same data, the same page
    with pytest.raises(ValueError, match="dtype int64"):
        pack({}, {"bad": np.zeros(2, np.int64)})


def test_quantised_channels_are_within_one_step() -> None:
    rng = np.random.default_rng(1)
    walk = np.clip(np.cumsum(rng.normal(0, 2, (500, 30)), axis=0) + 120, 0, 240)
    back = undelta_u16(delta_u16(walk, 240.0), 240.0)
    assert np.abs(back - walk).max() <= 240.0 / Q_LEVELS
    assert np.abs(undelta_u16(delta_u16(np.full((3, 2), 999.0), 240.0), 240.0) - 240).max() == 0
    with pytest.raises(ValueError, match="top"):
        delta_u16(walk, 0.0)


def _knowledge(rows: int) -> DecisionKnowledge:
    ids = np.arange(rows)
    return DecisionKnowledge(np.array([-1]), np.array([0, rows]), ids, np.zeros((rows, 5)),
                             np.array([0, 0]), ids[:0], np.zeros((0, 5)))  # fmt: skip


def test_the_explanations_are_spread_evenly_within_the_budget() -> None:
    ks = [_knowledge(10), None, *[_knowledge(10) for _ in range(9)]]
    assert chosen(ks, budget=1000) == {0, *range(2, 11)}  # all fit
    picked = chosen(ks, budget=40)
    assert 0 in picked and sum(knowledge_rows(ks[i]) for i in picked) <= 40
    present = [i for i, k in enumerate(ks) if k is not None]
    order = sorted(picked)
    gaps = {present.index(b) - present.index(a) for a, b in itertools.pairwise(order)}
    assert len(gaps) == 1  # every k-th
    assert chosen(ks, budget=5) == {0}  # not even one fits: the first alone


def test_the_details_round_trip_and_a_trace_without_them_is_refused(
    small: Traced, tmp_path: Path
) -> None:
    trace = small.trace
    assert trace.details is not None and trace.details.has_knowledge
    trace.save(tmp_path / "t.npz", {"x": 1})
    back = Trace.load(tmp_path / "t.npz")
    assert Trace.load_meta(tmp_path / "t.npz") == {"x": 1}
    assert back.details is not None
    for a, b in zip(trace.details.knowledge, back.details.knowledge, strict=True):
        assert (a is None) == (b is None)
        if a is not None and b is not None:
            for f in dataclasses.fields(a):
                assert np.array_equal(getattr(a, f.name), getattr(b, f.name)), f.name
    for name in ("move", "unit", "need", "attacks"):
        assert np.array_equal(getattr(trace.details, name), getattr(back.details, name))
    assert back.details.disengaged_at == trace.details.disengaged_at
    old = dataclasses.replace(trace, details=None)  # as saved before the details existed
    old.save(tmp_path / "old.npz")
    assert Trace.load(tmp_path / "old.npz").details is None
    with pytest.raises(ConfigError, match="trace: holds no decision data"):
        check_trace(old)


def test_the_page_holds_the_trial_its_events_and_its_explanations(small: Traced) -> None:
    header, arrays = unpack(page_data([page_trial(small)]))
    (t,) = header["trials"]
    trace = small.trace
    assert len(t["decisions"]) == len(trace.decision_ticks) == len(t["docs"])
    assert len(t["events"]["kills"]) == small.record["aliens_killed"]
    assert len(t["events"]["deaths"]) == small.record["explorers_lost"]
    assert np.array_equal(arrays["t0.ticks"], trace.ticks)
    assert np.array_equal(arrays["t0.alive"], trace.alive)
    n_e = trace.n_explorers
    assert np.array_equal(arrays["t0.series"][:, 0], trace.alive[:, :n_e].sum(axis=1))
    assert t["explainer"]["info"] == "complete" and t["explainer"]["needs_default"]
    for doc, k in zip(t["docs"], trace.details.knowledge, strict=True):  # type: ignore[union-attr]
        assert (doc is None) == (k is None)
        if doc is not None:
            assert doc["summaries"] == [s.to_dict() for s in summaries_from_knowledge(k)]
            assert len(doc["decide"]["decisions"]) == len(doc["summaries"])


def test_the_page_files_are_plain_package_data_with_their_placeholders() -> None:
    for name in ASSETS:
        assert len(asset(name)) > 100
    template = asset("template.html")
    for key in ("<!--GUTREE_TITLE-->", "/*GUTREE_CSS*/", "/*GUTREE_JS*/", "GUTREE_DATA"):
        assert template.count(key) == 1
    assert "</script" not in asset("replay.js").lower()  # it is inlined in a <script>


def test_the_wheel_ships_the_page_files(tmp_path: Path) -> None:
    import zipfile

    from hatchling.builders.wheel import WheelBuilder

    root = Path(__file__).resolve().parents[2]
    (wheel,) = WheelBuilder(str(root)).build(directory=str(tmp_path), versions=["standard"])
    names = set(zipfile.ZipFile(wheel).namelist())
    assert {f"gutree/render/html/{n}" for n in ASSETS} <= names


@pytest.mark.slow
def test_a_25v25_gut_fc_page_is_at_most_5_mb_and_explains_what_the_team_did(
    tmp_path: Path,
) -> None:
    traced = traced_trial(simulate_spec(25, 25, "gut-fc", "self", "complete", 0, 7))  # type: ignore[arg-type]
    assert traced.trace.every == 1  # a frame a tick
    page = write_html([traced], tmp_path / "fc.html")
    assert page.stat().st_size <= MAX_BYTES_25
    text = page.read_text()
    assert re.search(r"<title>gut-fc vs self aliens \(complete\), 25v25, seed 7: (won|lost)", text)
    header, _ = unpack(decode(text.split('id="gutree-data">', 1)[1].split("<", 1)[0]))
    (t,) = header["trials"]
    trace = traced.trace
    explained = 0
    for d, doc in enumerate(t["docs"]):
        if doc is None:
            continue
        explained += 1
        (dec,) = doc["decide"]["decisions"]  # one team, one summary
        code = {"attack": ATTACK, "defend": DEFEND}[dec["formation"]]
        members = np.array(dec["member_ids"])
        met = np.array(dec["member_needs"]) == "met"
        assert np.all(trace.decision_formation[d][members[met]] == code)  # what the team did
        engaged = trace.decision_target[d][members[met]]
        assert set(engaged[engaged >= 0].tolist()) <= set(dec["target_ids"])
    assert explained == sum(k is not None for k in trace.details.knowledge) > 10  # type: ignore[union-attr]

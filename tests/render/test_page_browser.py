"""The replay page in a real browser: Debian's Chromium, headless, network off
(``browser.py``). A GUT (FC) trial and a GUT (NC) trial of 10 v 10 with two mountains,
the same seed; one page of the first, one of both side by side.

What is checked: the page loads with no console error and asks the network for nothing;
at a given tick it shows the agents, the alive counts and the HP the trace holds then; play
advances time, the scrubber and the keys move it; the explanation shown for a decision
holds the numbers ``gutree decide --json`` gives for that decision's downloaded summary;
and the scene's picture matches a stored reference (tolerance below).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import Browser

from gutree.cli.simulate import simulate_spec
from gutree.domain.explore.codes import ATTACK, CIRCLE, DEFEND, HOLD, RETREAT
from gutree.experiments.replay import Traced, traced_trial, write_html
from gutree.render.pack import Q_LEVELS
from helpers.browser import chromium, open_page
from helpers.cli import run_cli

pytestmark = pytest.mark.slow

REFERENCE = Path(__file__).with_name("reference") / "scene-fc-10v10-m2-s2.png"
#: The tick of the screenshot and of the scene checks.
TICK = 1200
#: Screenshot tolerance: at most 1% of the pixels may differ by more than 48 (of 255) in
#: a channel, and the mean absolute difference must stay under 2 (antialiasing and font
#: hinting differ between Chromium builds; a moved agent or a missing layer does not
#: pass: one explorer is about 0.1% of the picture, a layer of lines several %).
PIXEL_LIMIT, SHARE_LIMIT, MEAN_LIMIT = 48, 0.01, 2.0


def _spec(policy: str) -> object:
    return simulate_spec(10, 10, policy, "self", "complete", 2, 2)


@pytest.fixture(scope="module")
def fc() -> Traced:
    return traced_trial(_spec("gut-fc"))  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def nc() -> Traced:
    return traced_trial(_spec("gut-nc"))  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def pages(tmp_path_factory: pytest.TempPathFactory, fc: Traced, nc: Traced) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("pages")
    return {"one": write_html([fc], d / "one.html"), "two": write_html([fc, nc], d / "two.html")}


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    with chromium() as b:
        yield b


def _state(tr: Traced, k: int, i: int) -> str:
    t, n_e = tr.trace, tr.trace.n_explorers
    assert t.details is not None
    if not t.alive[k, i]:
        return "dead"
    if i >= n_e:
        return "attack" if t.target[k, i] >= 0 else "advance"
    move = t.details.move[k, i]
    form = t.formation[k, i]
    if move in (RETREAT, HOLD):
        return "retreat" if move == RETREAT else "hold"
    return {ATTACK: "attack", DEFEND: "defend", CIRCLE: "circle"}.get(int(form), "advance")


def test_the_page_loads_with_no_console_error_and_no_network(
    browser: Browser, pages: dict[str, Path]
) -> None:
    for name in ("one", "two"):
        with open_page(browser, pages[name]) as p:
            p.page.wait_for_timeout(300)
            assert p.errors == []
            assert p.requests == []  # everything is in the file
            assert p.page.locator("#shortcuts kbd").count() >= 10  # the keys are listed


def test_at_a_tick_the_page_shows_what_the_trace_holds(
    browser: Browser, pages: dict[str, Path], fc: Traced
) -> None:
    trace = fc.trace
    k = int(np.searchsorted(trace.ticks, TICK, side="right")) - 1
    with open_page(browser, pages["one"], f"#tick={TICK}") as p:
        shown = p.gutree("agentsAt(0)")
        assert shown["tick"] == int(trace.ticks[k]) == TICK  # a frame a tick at 10 v 10
        map_step = float(max(trace.map_size)) / Q_LEVELS
        hp_step = float(max(fc.config.initial_hp, trace.hp.max())) / Q_LEVELS
        n_e = trace.n_explorers
        for i, a in enumerate(shown["agents"]):
            assert a["side"] == ("explorer" if i < n_e else "alien")
            assert a["alive"] == bool(trace.alive[k, i])
            assert a["state"] == _state(fc, k, i)
            assert abs(a["x"] - trace.positions[k, i, 0]) <= map_step
            assert abs(a["y"] - trace.positions[k, i, 1]) <= map_step
            assert abs(a["hp"] - trace.hp[k, i]) <= hp_step
        readout = p.page.locator("#readout-0")
        alive_e, alive_a = int(trace.alive[k, :n_e].sum()), int(trace.alive[k, n_e:].sum())
        assert readout.locator("[data-k=tick]").inner_text() == str(TICK)
        assert readout.locator("[data-k=alive-e]").inner_text() == f"{alive_e}/{n_e}"
        assert readout.locator("[data-k=alive-a]").inner_text() == f"{alive_a}/{trace.n_aliens}"
        hp = 100 * trace.hp[k, :n_e][trace.alive[k, :n_e]].sum() / (n_e * fc.config.initial_hp)
        assert readout.locator("[data-k=hp-e]").inner_text() == f"{hp:.1f}"


def test_play_advances_time_and_the_scrubber_and_keys_move_it(
    browser: Browser, pages: dict[str, Path], fc: Traced
) -> None:
    ticks = fc.trace.decision_ticks.tolist()
    with open_page(browser, pages["one"]) as p:
        page = p.page
        assert p.gutree("tick") == 0
        page.click("#btn-play")
        page.wait_for_timeout(600)
        assert p.gutree("playing") and p.gutree("tick") > 0  # 8x: 240 ticks a second
        page.click("#btn-play")
        paused = p.gutree("tick")
        page.wait_for_timeout(200)
        assert not p.gutree("playing") and p.gutree("tick") == paused
        page.locator("#scrub").fill("500")
        assert p.gutree("tick") == 500 and page.evaluate("location.hash") == "#tick=500"
        page.keyboard.press("ArrowRight")
        assert p.gutree("tick") == 501
        page.keyboard.press("Shift+ArrowRight")
        assert p.gutree("tick") == 601
        page.keyboard.press("ArrowLeft")
        assert p.gutree("tick") == 600
        page.keyboard.press("]")
        after = min(t for t in ticks if t > 600)
        assert p.gutree("tick") == after
        page.keyboard.press("[")
        assert p.gutree("tick") == max(t for t in ticks if t < after)
        page.keyboard.press("End")
        assert p.gutree("tick") == int(fc.trace.ticks[-1])
        page.keyboard.press("Home")
        assert p.gutree("tick") == 0
        page.keyboard.press("+")
        assert p.gutree("speed") == 16
        page.keyboard.press("-")
        page.keyboard.press("-")
        assert p.gutree("speed") == 4
        assert not page.is_checked("#show-sensing")
        page.keyboard.press("s")
        assert page.is_checked("#show-sensing")
        page.click("#btn-tick-fwd")
        assert p.gutree("tick") == 1 and page.evaluate("location.hash") == "#tick=1"
        assert p.errors == []


def _dom_step(p: object, i: int) -> dict[str, object]:
    page = p.page  # type: ignore[attr-defined]
    level = page.locator(f"#level-{i}")
    cells = level.locator("td").evaluate_all(
        "tds => tds.map(td => [Number(td.dataset.row), Number(td.dataset.col),"
        " Number(td.querySelector('.num').dataset.v), td.classList.contains('chosen')])"
    )
    vectors = level.locator(".vector").evaluate_all(
        "vs => vs.map(v => [...v.querySelectorAll('.num')].map(n => Number(n.dataset.v)))"
    )
    nums = level.locator("p .num").evaluate_all("ns => ns.map(n => Number(n.dataset.v))")
    return {"cells": cells, "vectors": vectors, "numbers": nums}


def test_a_decision_explained_holds_the_numbers_of_gutree_decide_json(
    browser: Browser,
    pages: dict[str, Path],
    fc: Traced,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert fc.trace.details is not None
    explained = [d for d, k in enumerate(fc.trace.details.knowledge) if k is not None]
    d = explained[len(explained) // 2]
    with open_page(browser, pages["one"]) as p:
        p.page.click(f"#decision-0-{d}")
        title = p.page.locator("#decision-title").inner_text()
        assert title == f"decision #{d + 1} at tick {int(fc.trace.decision_ticks[d])}"
        assert p.gutree("tick") == int(fc.trace.decision_ticks[d])  # the cursor moved there
        steps = [_dom_step(p, i) for i in range(3)]
        joint = p.page.locator("#joint .num").evaluate_all("ns => ns.map(n => Number(n.dataset.v))")
        path_text = p.page.locator("#map-path").inner_text()
        with p.page.expect_download() as summary_dl:
            p.page.click("#download-summary")
        summary = tmp_path / "summary.json"
        summary_dl.value.save_as(summary)
        with p.page.expect_download() as decide_dl:
            p.page.click("#download-decide")
        offered = tmp_path / "decide.json"
        decide_dl.value.save_as(offered)
        assert p.errors == []
    code, out, err = run_cli(["decide", str(summary), "--json"], capsys)
    assert code == 0, err
    cli = json.loads(out)
    assert json.loads(offered.read_text()) == cli  # the page's download is the command's output
    tree = cli["decisions"][0]["tree"]
    for dom, step in zip(steps, tree["steps"], strict=True):
        for row, col, value, chosen in dom["cells"]:  # type: ignore[attr-defined]
            assert value == step["payoff"][row][col]  # the same float, not rounded
            assert chosen == (row == step["row"] and col == step["col"])
        assert dom["vectors"] == [step["row_strategy"], step["col_strategy"]]
        assert step["value"] in dom["numbers"]  # type: ignore[operator]
        assert step["situation_probs"][step["row"]][step["col"]] in dom["numbers"]  # type: ignore[operator]
    assert joint == [tree["joint_probability"], tree["map_probability"]]
    chosen = [f"{s['row_labels'][s['row']]} / {s['col_labels'][s['col']]}" for s in tree["steps"]]
    assert path_text == "MAP path: " + " \u2192 ".join(chosen)


def test_clicking_an_explorer_explains_the_decision_in_force_for_it(
    browser: Browser, pages: dict[str, Path], fc: Traced
) -> None:
    with open_page(browser, pages["one"], f"#tick={TICK}") as p:
        agent = next(a for a in p.gutree("agentsAt(0)")["agents"] if a["alive"])
        box = p.page.locator("#scene-0").bounding_box()
        assert box is not None
        p.page.mouse.click(box["x"] + agent["sx"], box["y"] + agent["sy"])
        assert fc.trace.details is not None
        ticks = fc.trace.decision_ticks
        knowledge = fc.trace.details.knowledge
        in_force = max(
            d for d in range(len(ticks)) if ticks[d] <= TICK and knowledge[d] is not None
        )
        title = p.page.locator("#decision-title").inner_text()
        assert title == f"decision #{in_force + 1} at tick {int(ticks[in_force])}"
        assert p.gutree("tick") == TICK  # the cursor stays


def test_two_trials_play_on_one_clock(
    browser: Browser, pages: dict[str, Path], fc: Traced, nc: Traced
) -> None:
    last = max(int(fc.trace.ticks[-1]), int(nc.trace.ticks[-1]))
    shorter = min(int(fc.trace.ticks[-1]), int(nc.trace.ticks[-1]))
    with open_page(browser, pages["two"]) as p:
        assert p.gutree("lastTick") == last
        assert p.page.locator("#scenes canvas").count() == 2
        assert p.page.locator("#timelines canvas.strip").count() == 2
        p.page.locator("#scrub").fill(str(shorter + 50))
        ticks = [p.page.locator(f"#readout-{i} [data-k=tick]").inner_text() for i in (0, 1)]
        assert sorted(int(t) for t in ticks) == [shorter, shorter + 50]  # one ended, one goes on
        rows = p.page.locator("#decision-list div").all_inner_texts()
        assert len(rows) == len(fc.trace.decision_ticks) + len(nc.trace.decision_ticks)
        assert {r.split(" ", 1)[0] for r in rows} == {"A", "B"}
        assert p.errors == []


def test_the_benchmark_in_the_page_reports_frame_times(
    browser: Browser, pages: dict[str, Path]
) -> None:
    with open_page(browser, pages["one"]) as p:
        result = p.page.evaluate("window.gutree.bench(0.5, 8)")
        assert result["frames"] > 0 and result["ticks_played"] > 0
        assert result["median_ms"] > 0 and result["agents"] == [20]


def scene_picture(browser: Browser, page: Path) -> np.ndarray:
    """The scene canvas at :data:`TICK`, as an ``(H, W, 3)`` array."""
    from io import BytesIO

    from PIL import Image

    with open_page(browser, page, f"#tick={TICK}") as p:
        p.page.wait_for_timeout(200)
        png = p.page.locator("#scene-0").screenshot()
    return np.asarray(Image.open(BytesIO(png)).convert("RGB"), dtype=np.int16)


def test_the_scene_matches_the_stored_picture(browser: Browser, pages: dict[str, Path]) -> None:
    from PIL import Image

    got = scene_picture(browser, pages["one"])
    want = np.asarray(Image.open(REFERENCE).convert("RGB"), dtype=np.int16)
    assert got.shape == want.shape
    diff = np.abs(got - want).max(axis=2)
    assert (diff > PIXEL_LIMIT).mean() <= SHARE_LIMIT
    assert np.abs(got - want).mean() <= MEAN_LIMIT


if __name__ == "__main__":  # rewrite the reference picture (say why in the commit)
    import tempfile

    with tempfile.TemporaryDirectory() as tmp, chromium() as b:
        path = write_html([traced_trial(_spec("gut-fc"))], Path(tmp) / "one.html")  # type: ignore[arg-type]
        from PIL import Image

        REFERENCE.parent.mkdir(exist_ok=True)
        Image.fromarray(scene_picture(b, path).astype(np.uint8)).save(REFERENCE)
        print(f"wrote {REFERENCE}")

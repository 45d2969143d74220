"""Frame rate of the replay page in headless Chromium: a 25v25 GUT (FC) page and a
1,000 v 1,000 page (``docs/render.md``, "Speed").

Run: ``.venv/bin/python benchmarks/bench_render.py [--seconds 8] [--speed 8]
[--large-policy gut-fc] [--sizes 25,1000] [--pages DIR] [--quick]``

Each page is built as ``gutree simulate --html`` builds it (the trial traced, a frame a
tick up to 200 agents and one every ``ceil(agents / 200)`` ticks above, then interpolated)
and opened from disk in Debian's Chromium, headless, network off, with the flags of the
page's tests (``tests/helpers/browser.py``), on a 1400 x 1000 viewport. In the page,
``window.gutree.bench(seconds, speed, start)`` plays at ``speed`` (8x = 240 ticks a
second) and records the time of every ``requestAnimationFrame`` callback; each frame
draws the whole scene and moves the timeline's cursor. Three runs a page: from tick 0
with the default layers (units, targets, hits, bars), from the middle of the trial (the
fight) with the default layers, and from the middle with every layer on (sensing and
communication ranges, the communication graph). fps = frames / seconds; the median, 95th
percentile and longest frame time are printed too. Chromium caps the callbacks at 60 a
second, so 60 fps means every frame was ready in time.

Pages are kept in ``--pages`` (default ``results/render/``, ignored by git) and reused
when present (the 1,000 v 1,000 GUT (FC) trial takes about 5 minutes to play on 2 shared
cores); ``--quick`` measures 10v10 and 50v50 pages for 1 s each (a smoke run, what the
test of this script runs). Results: ``benchmarks/results/render.json`` (``--quick``:
``render.json`` beside the pages).
"""

from __future__ import annotations

import argparse
import datetime
import json
import platform
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from gutree.cli.simulate import simulate_spec  # noqa: E402
from gutree.experiments.replay import traced_trial, write_html  # noqa: E402
from helpers.browser import chromium, open_page  # noqa: E402  (the page tests' Chromium)

#: Where the pages are kept (git ignores results/) and where the numbers go.
PAGES = ROOT / "results" / "render"
RESULTS = Path(__file__).resolve().parent / "results"
ALL_LAYERS = {"units": True, "targets": True, "hits": True, "bars": True, "sensing": True,
              "comm": True, "graph": True}  # fmt: skip


def build(size: int, policy: str, pages: Path) -> Path:
    """The page of a ``size`` v ``size`` trial of ``policy`` (seed 7, no mountains)."""
    path = pages / f"{policy}-{size}v{size}.html"
    if path.exists():
        return path
    start = time.perf_counter()
    traced = traced_trial(simulate_spec(size, size, policy, "self", "complete", 0, 7))
    played = time.perf_counter() - start
    write_html([traced], path)
    page = time.perf_counter() - start - played
    print(f"built {path.name}: trial {played:.0f} s, page {page:.0f} s, "
          f"{path.stat().st_size / 1e6:.2f} MB, {traced.trace.n_frames} frames, "
          f"{len(traced.trace.decision_ticks)} decisions", flush=True)  # fmt: skip
    return path


def measure(path: Path, seconds: float, speed: int) -> list[dict[str, object]]:
    """The three runs of the module docstring on one page."""
    out = []
    with chromium() as browser, open_page(browser, path) as opened:
        last = int(opened.gutree("lastTick"))
        runs = (("tick 0", 0, None), ("the fight", last // 2, None),
                ("the fight, every layer", last // 2, ALL_LAYERS))  # fmt: skip
        for label, start, layers in runs:
            if layers:
                opened.page.evaluate(f"window.gutree.setLayers({json.dumps(layers)})")
            result = opened.page.evaluate(f"window.gutree.bench({seconds}, {speed}, {start})")
            result.update(page=path.name, run=label, megabytes=round(path.stat().st_size / 1e6, 2))
            out.append(result)
            print(f"{path.name:24} {label:24} {result['fps']:6.1f} fps  median "
                  f"{result['median_ms']:5.1f} ms  p95 {result['p95_ms']:5.1f} ms  max "
                  f"{result['max_ms']:6.1f} ms  ({result['ticks_played']} ticks)",
                  flush=True)  # fmt: skip
        if opened.errors:
            raise RuntimeError(f"{path.name}: console errors {opened.errors}")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=8.0, help="seconds a run")
    ap.add_argument("--speed", type=int, default=8, help="playback speed (1 to 64)")
    ap.add_argument("--sizes", default="25,1000", help="agents a side, one page each")
    ap.add_argument("--large-policy", default="gut-fc", help="explorer policy above 25 a side")
    ap.add_argument("--pages", type=Path, default=PAGES, help="where pages are kept")
    ap.add_argument("--quick", action="store_true", help="10v10 and 50v50, 1 s a run")
    args = ap.parse_args()
    sizes = [10, 50] if args.quick else [int(s) for s in args.sizes.split(",")]
    seconds = 1.0 if args.quick else args.seconds
    args.pages.mkdir(parents=True, exist_ok=True)
    results = []
    for size in sizes:
        policy = "gut-fc" if size <= 25 else args.large_policy
        results += measure(build(size, policy, args.pages), seconds, args.speed)
    report = {
        "date": datetime.date.today().isoformat(),
        "machine": f"{platform.machine()}, {platform.system()}",
        "seconds": seconds,
        "speed": args.speed,
        "results": results,
    }
    out = args.pages / "render.json" if args.quick else RESULTS / "render.json"
    out.write_text(json.dumps(report, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

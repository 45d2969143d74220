"""``benchmarks/bench_render.py --quick`` builds two pages, measures them in the headless
browser and writes its results (no speed is asserted: speed is never measured by a test)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_render.py"


@pytest.mark.slow
def test_quick_mode_measures_every_page_and_run(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, str(SCRIPT), "--quick", "--pages", str(tmp_path)],
                          capture_output=True, text=True, timeout=900)  # fmt: skip
    assert done.returncode == 0, done.stderr
    report = json.loads((tmp_path / "render.json").read_text())
    runs = [(r["page"], r["run"]) for r in report["results"]]
    pages = ["gut-fc-10v10.html", "gut-fc-50v50.html"]
    labels = ["tick 0", "the fight", "the fight, every layer"]
    assert runs == [(p, label) for p in pages for label in labels]
    for r in report["results"]:
        assert r["frames"] > 0 and r["fps"] > 0 and r["median_ms"] > 0 and r["ticks_played"] > 0
        assert r["fps"] == pytest.approx(r["frames"] / r["seconds"])
    assert all(r["layers"]["graph"] for r in report["results"][2::3])  # every layer on

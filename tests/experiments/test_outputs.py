"""Tables, figures and both reports from a small synthetic run (fake trial function)."""

from __future__ import annotations

import base64
import csv
from pathlib import Path

import pytest

from gutree.experiments import agreement as agr
from gutree.experiments import paper
from gutree.experiments.backends import LocalBackend
from gutree.experiments.grids import paper_cells, sweep_cells
from gutree.experiments.reproduce import reproduce
from gutree.experiments.store import load_records
from gutree.experiments.sweep import sweep
from gutree.policies import registry
from helpers.fake_trial import fake_trial_record

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("reproduce")
    result = reproduce(
        out,
        trials=4,
        seed=9,
        backend=LocalBackend(workers=1),
        trial_fn=fake_trial_record,
        progress=False,
    )
    assert result.stats.ran == len(paper_cells()) * 4 == 42 * 4
    return out


def test_records_and_files(run_dir: Path) -> None:
    records = load_records(run_dir)
    assert len(records) == 42 * 4
    for name in (
        "trials.parquet",
        "trials.csv",
        "report.md",
        "report.html",
        "tables/interaction_win_rate.md",
        "tables/interaction_win_rate.csv",
        "tables/system_utility.md",
        "tables/system_utility.csv",
        "tables/cells.csv",
    ):
        assert (run_dir / name).is_file(), name
    for stem in (
        "interaction_avg_hp",
        "interaction_lost_per_kill",
        "interaction_hp_per_kill",
        "information_avg_hp",
        "information_lost_per_kill",
        "information_hp_per_kill",
        "mountains_hp_per_win",
        "mountains_energy_per_win",
        "mountains_lost_per_win",
    ):
        png = run_dir / "figures" / f"{stem}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", stem
        assert (run_dir / "figures" / f"{stem}.svg").read_text().lstrip().startswith("<?xml")


def test_tables_show_ours_beside_the_paper(run_dir: Path) -> None:
    md = (run_dir / "tables" / "interaction_win_rate.md").read_text()
    assert "GUT (FC) paper" in md and "70%" in md  # the paper's 20v30 GUT (FC)
    util = (run_dir / "tables" / "system_utility.md").read_text()
    assert "70% / 1077.37 / 2649.80" in util
    csv_text = (run_dir / "tables" / "system_utility.csv").read_text()
    assert "Com WR_low" in csv_text.splitlines()[0]


def test_reports(run_dir: Path) -> None:
    md = (run_dir / "report.md").read_text()
    for section in ("## Tables", "## Figures", "## The paper's claims", "## Decision landscape"):
        assert section in md
    assert "GUT (FC) wins more than gut-nc at 20v30" in md
    html = (run_dir / "report.html").read_text()
    assert 'src="figures/' not in html  # self-contained
    payload = html.split("data:image/png;base64,", 1)[1].split('"', 1)[0]
    assert base64.b64decode(payload)[:4] == b"\x89PNG"


def test_the_report_opens_with_the_agreement_picture_and_the_table_follows(run_dir: Path) -> None:
    md = (run_dir / "report.md").read_text()
    opening = md.index("## Where this run agrees with the paper")
    picture = md.index("![agreement](figures/agreement.png)")
    assert (
        opening < picture < md.index("## Tables") < md.index("| 20v30 GUT (FC) | win rate | 70% |")
    )
    png = run_dir / "figures" / "agreement.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    html_text = (run_dir / "report.html").read_text()
    top = html_text.split("<h2>Where this run agrees with the paper</h2>", 1)[1].split("<h2>", 1)[0]
    assert 'alt="agreement" src="data:image/png;base64,' in top and "<table>" not in top
    assert "Replays" not in md  # a fake trial function: no replay of real trials
    assert "Claims (" in md and "supported" in md.split("## Tables")[0]
    rows = list(csv.DictReader((run_dir / "tables" / "agreement.csv").open()))
    assert len(rows) == 66 and {r["status"] for r in rows} <= set(agr.STATUSES)
    assert not any(r["status"] == agr.NOT_RUN for r in rows)  # the grid covers the paper
    claims = list(csv.DictReader((run_dir / "tables" / "claims.csv").open()))
    assert claims and all(c["verdict"] in md for c in claims)
    claims_md = md.split("## The paper's claims")[1].split("## Decision landscape")[0]
    assert len(claims) == claims_md.count("\n| ") - 1  # minus the header row
    html = (run_dir / "report.html").read_text()
    assert html.index("<h2>Where this run agrees with the paper</h2>") < html.index("<h2>Tables")


def test_the_report_compares_the_reference_cell_with_the_authors(run_dir: Path) -> None:
    md = (run_dir / "report.md").read_text()
    agreement = md.index("## Where this run agrees with the paper")
    section = md.index("## Against the authors' records")
    assert agreement < section < md.index("## Tables")
    authors = md[section : md.index("## Tables")]
    rows = list(csv.DictReader((run_dir / "tables" / "authors.csv").open()))
    assert len(rows) == 18 and {r["ours n"] for r in rows} == {"4"}
    within = sum(r["within 2 SE"] == "yes" for r in rows)
    assert f"**{within} of 18 statistics within 2 combined standard errors.**" in authors
    assert "| GUT (NC) | attack share |" in authors
    assert "### Attack share per policy and cell" in authors
    assert "![attack_share](figures/attack_share.png)" in authors and "n/a (not 0)" in authors
    png = run_dir / "figures" / "attack_share.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 1000
    html = (run_dir / "report.html").read_text()
    h2 = html.index("<h2>Against the authors&#x27; records</h2>")
    assert (
        html.index("<h2>Where this run agrees with the paper</h2>") < h2 < html.index("<h2>Tables")
    )
    part = html[h2 : html.index("<h2>Tables")]
    assert "<h3>Attack share per policy and cell</h3>" in part and "data:image/png;base64," in part


def test_html_renders_the_landscape_and_every_policy(run_dir: Path) -> None:
    html = (run_dir / "report.html").read_text()
    land = html.split("<h2>Decision landscape</h2>", 1)[1]
    assert "<h3>Explore GUT decision landscape</h3>" in land
    assert "<table>" in land and "|---|" not in land and "<p>###" not in land
    assert "<code>landscape/</code>" in land
    win_table = html.split("<h3>Win rate comparison", 1)[1].split("</table>", 1)[0]
    for name in registry.EXPLORER_POLICIES:
        label = paper.POLICY_LABELS.get(name, name)
        assert f"<th>{label} WR</th>" in win_table, name


def test_the_duplicated_paper_figure_is_not_shown(run_dir: Path) -> None:
    md = (run_dir / "report.md").read_text()
    section = md.split("### interaction_avg_hp", 1)[1].split("### ", 1)[0]
    assert "explorer_average_hp_cost.png` is byte-identical" in section
    assert "![paper" not in section
    assert "QMIX_GUT = GUT (NC)" in section
    mountain = md.split("### mountains_hp_per_win", 1)[1].split("### ", 1)[0]
    assert "![paper mountains_hp_per_win]" in mountain and "Int.+Unint. =" in mountain


def test_rerun_is_a_noop_and_identical(run_dir: Path) -> None:
    before = load_records(run_dir)
    again = reproduce(
        run_dir,
        trials=4,
        seed=9,
        backend=LocalBackend(workers=1),
        trial_fn=fake_trial_record,
        progress=False,
    )
    assert again.stats.ran == 0 and again.stats.skipped == 42 * 4
    assert load_records(run_dir) == before


def test_sweep_with_a_never_winning_cell_reports_na(tmp_path: Path) -> None:
    cells = sweep_cells([20], [30], ["gut-fc", "never-wins"])
    sweep(
        cells,
        tmp_path,
        trials=5,
        seed=2,
        backend=LocalBackend(workers=1),
        trial_fn=fake_trial_record,
        progress=False,
    )
    rows = (tmp_path / "tables" / "cells.md").read_text().splitlines()
    never = next(r for r in rows if "never-wins" in r)
    cols = [c.strip() for c in never.strip("|").split("|")]
    assert cols[9].startswith("0%") and cols[10] == "n/a" and cols[11] == "n/a"
    assert "inf" not in never
    csv_row = next(
        r for r in (tmp_path / "tables" / "cells.csv").read_text().splitlines() if "never-wins" in r
    )
    assert ",,," in csv_row  # n/a is an empty field, never 0 or inf
    assert (tmp_path / "figures" / "sweep_avg_hp.png").is_file()
    for report in ("report.md", "report.html"):  # no empty section of what a sweep has not
        assert "Decision landscape" not in (tmp_path / report).read_text()


def test_sweep_figures_label_boxes_by_what_differs_and_name_the_quantity() -> None:
    from gutree.experiments.figures import QUANTITIES, shared_parts, short_labels

    cells = ["sweep/5v30/gut-fc/self/complete/m0", "sweep/20v30/gut-nc/self/complete/m0"]
    assert short_labels(cells) == ["5v30 gut-fc", "20v30 gut-nc"]
    assert shared_parts(cells) == "self complete m0"
    assert short_labels(cells[:1]) == ["sweep/5v30/gut-fc/self/complete/m0"]  # nothing differs
    assert QUANTITIES["lost_per_kill"][0] == "Explorers lost per alien killed"
    assert QUANTITIES["hp_per_kill"][0] == "HP cost per alien killed"


def test_a_reproduce_run_of_real_trials_links_a_replay_page_per_interaction_cell(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from gutree.experiments.replay import REPLAYS_DIR
    from gutree.experiments.spec import Cell
    from gutree.render.pack import decode, unpack

    monkeypatch.delenv("GUTREE_TRIAL_FN", raising=False)  # the real simulator
    cells = [Cell("interaction", 5, 4, p, "self", "complete", 0) for p in ("gut-fc", "rush")]
    cells.append(Cell("information", 5, 4, "gut-fc", "self", "linear", 0))
    sweep(cells, tmp_path, trials=2, seed=3, backend=LocalBackend(workers=1), progress=False,
          kind="reproduce")  # fmt: skip
    pages = sorted((tmp_path / REPLAYS_DIR).iterdir())
    assert [p.name for p in pages] == [
        "interaction_5v4_gut-fc_self_complete_m0.html",
        "interaction_5v4_rush_self_complete_m0.html",
    ]  # the interaction cells only
    md = (tmp_path / "report.md").read_text()
    section = md.split("## Replays: one trial of each interaction cell", 1)[1].split("\n## ", 1)[0]
    for page in pages:
        assert f"]({REPLAYS_DIR}/{page.name})" in section
        text = page.read_text()
        header, _ = unpack(decode(text.split('id="gutree-data">', 1)[1].split("<", 1)[0]))
        (t,) = header["trials"]
        assert t["facts"]["trial"] == 0 and t["facts"]["cell"] == page.stem.replace("_", "/")
    html_text = (tmp_path / "report.html").read_text()
    assert f'<a href="{REPLAYS_DIR}/{pages[0].name}">' in html_text

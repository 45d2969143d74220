"""The agreement table, the too-few-wins rule, registered policies in the tables, the
paper's duplicated figure, figure labels and the markdown renderer of the report."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from types import MappingProxyType
from typing import Any

import pytest

from gutree.experiments import agreement as agr
from gutree.experiments import paper
from gutree.experiments.claims import Claim
from gutree.experiments.figures import tick_labels
from gutree.experiments.mdhtml import inline, markdown_to_html
from gutree.experiments.report import PACKAGED_FIGURES, duplicate_note
from gutree.experiments.stats import (
    MIN_POSITIVE,
    NA,
    TOO_FEW_KILLS,
    TOO_FEW_WINS,
    Interval,
    too_few_for_interval,
)
from gutree.experiments.summary import summarize, summarize_cell
from gutree.experiments.tables import NO_PAPER_VALUE, NOT_RUN, interaction_table
from gutree.policies import registry

# -- the too-few-wins rule ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("interval", "positives", "thin"),
    [
        (Interval(5650.04, 1650.04, 5650.04), 3, True),  # high bound == estimate
        (Interval(5650.04, 5650.04, 7000.0), 3, True),  # low bound == estimate
        (Interval(100.0, 100.0 + 1e-8, 120.0), 5, True),  # within 1e-9 relative
        (Interval(100.0, 99.0, 120.0), 1, True),  # one won trial: never an interval
        (Interval(100.0, None, None), 5, True),  # bounds missing
        (Interval(100.0, 99.0, 120.0), MIN_POSITIVE, False),
        (Interval(100.0, 100.0 - 1e-6, 120.0), 5, False),  # close is not equal
        (NA, 0, False),  # n/a is n/a, not "too few"
    ],
)
def test_too_few_for_interval_rule(interval: Interval, positives: int, thin: bool) -> None:
    assert too_few_for_interval(interval, positives) is thin


def test_a_note_replaces_the_bounds_in_print() -> None:
    iv = Interval(5650.04, 1650.04, 5650.04, note=TOO_FEW_WINS)
    assert iv.format(2) == "5650.04 (too few wins for an interval)"
    assert Interval(1.0, 0.5, 1.5).format(2) == "1.00 [0.50, 1.50]"


def _record(trial: int, won: bool, energy: float, hp: float, killed: int) -> dict[str, Any]:
    return {
        "cell": "information/20v25/gut-fc/self/complete/m0",
        "trial": trial,
        "explorers": 20,
        "aliens": 25,
        "policy": "gut-fc",
        "alien_policy": "self",
        "info": "complete",
        "mountains": 0,
        "won": won,
        "explorer_energy_spent": energy,
        "explorer_hp_spent": hp,
        "explorers_lost": 3,
        "aliens_killed": killed,
    }


def test_one_win_in_three_is_marked_and_many_wins_are_not() -> None:
    few = [_record(0, True, 900.0, 1650.04, 2), _record(1, False, 800.0, 2000.0, 0)]
    few.append(_record(2, False, 700.0, 2000.0, 0))
    s = summarize_cell(str(few[0]["cell"]), few, seed=1)
    assert s.wins == 1
    assert s.energy_per_win.note == TOO_FEW_WINS and s.hp_per_win.note == TOO_FEW_WINS
    assert s.lost_per_kill.note == TOO_FEW_KILLS  # one trial with a kill
    assert s.win_rate.note == ""  # Wilson intervals are never marked
    many = [
        _record(t, t % 4 != 0, 800.0 + 37.0 * t, 1500.0 + 91.0 * t, 2 + t % 3) for t in range(20)
    ]
    s = summarize_cell(str(many[0]["cell"]), many, seed=1)
    assert s.energy_per_win.note == "" and s.hp_per_win.note == "" and s.hp_per_kill.note == ""


# -- the agreement rows --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("ours", "bootstrap", "status"),
    [
        (None, False, agr.NOT_RUN),
        (NA, True, agr.NO_WIN),
        (Interval(0.5, 0.3, 0.7), False, agr.INSIDE),
        (Interval(0.5, 0.3, 0.7), True, agr.INSIDE),
        (Interval(0.5, 0.3, 0.6), False, agr.OUTSIDE),
        (Interval(0.85, 0.75, 0.9), False, agr.OUTSIDE),
        (Interval(0.8, 0.7, 0.9, note=TOO_FEW_WINS), True, TOO_FEW_WINS),
    ],
)
def test_status_rule(ours: Interval | None, bootstrap: bool, status: str) -> None:
    assert agr.status_of(0.7, ours, bootstrap) == status


def test_bounds_are_inside() -> None:
    assert agr.status_of(0.3, Interval(0.5, 0.3, 0.7), False) == agr.INSIDE
    assert agr.status_of(0.7, Interval(0.5, 0.3, 0.7), False) == agr.INSIDE


def test_every_paper_value_has_a_row() -> None:
    rows = agr.agreements([])
    n_interaction = sum(len(v) for v in paper.INTERACTION_WIN_RATE.values())
    n_utility = 3 * sum(len(v) for v in paper.SYSTEM_UTILITY.values())
    assert len(rows) == n_interaction + n_utility == 66
    assert {r.status for r in rows} == {agr.NOT_RUN}
    assert rows[0].cell == "20v30 GUT (NC)" and rows[-1].cell == "25:25 m2 Incom Poly"
    text = agr.agreement_csv(rows)
    parsed = list(csv.DictReader(io.StringIO(text)))
    assert len(parsed) == 66 and parsed[-1]["statistic"] == agr.HP_PER_WIN
    assert float(parsed[-1]["paper"]) == 3742.98 and parsed[-1]["ours"] == ""


def test_rows_match_the_right_cell() -> None:
    base = _record(0, True, 1000.0, 2000.0, 3)
    records = []
    for t in range(10):
        r = dict(base, trial=t, won=t < 7, explorer_energy_spent=1000.0 + 10 * t)
        r.update(cell="mountains/25v25/gut-fc/qmix-greedy/linear/m2", explorers=25, aliens=25)
        r.update(alien_policy="qmix-greedy", info="linear", mountains=2)
        records.append(r)
    rows = agr.agreements(list(summarize(records, seed=3).values()))
    mine = [r for r in rows if r.status != agr.NOT_RUN]
    assert [r.cell for r in mine] == ["25:25 m2 Incom L"] * 3
    win = mine[0]
    assert win.statistic == agr.WIN_RATE and win.paper == 0.70 and win.wins == 7
    assert win.ours is not None and win.ours.estimate == pytest.approx(0.7)
    assert win.status == agr.INSIDE


def test_claim_counts_and_claims_csv() -> None:
    claims = [
        Claim("a", "A, with a comma", "d", 1, Interval(1.0, 0.5, 1.5), "supported"),
        Claim("b", "B", "d", -1, NA, "not resolved"),
    ]
    assert agr.claim_counts(claims) == {"supported": 1, "contradicted": 0, "not resolved": 1}
    parsed = list(csv.DictReader(io.StringIO(agr.claims_csv(claims))))
    assert parsed[0]["claim"] == "A, with a comma" and parsed[0]["low"] == "0.5"
    assert parsed[1]["estimate"] == "" and parsed[1]["verdict"] == "not resolved"
    lines = agr.summary_lines(agr.agreements([]), claims)
    assert "not run: 66" in lines[0]
    assert lines[1].startswith("Claims (2): 1 supported, 0 contradicted, 1 not resolved")


# -- every registered policy in the interaction table --------------------------------------


def test_interaction_table_shows_every_registered_policy(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    extra = {**registry.EXPLORER_POLICIES, "rush": object, "nearest": object}
    monkeypatch.setattr(registry, "EXPLORER_POLICIES", MappingProxyType(extra))
    records = []
    for policy in ("gut-fc", "rush"):
        for t in range(4):
            r = _record(t, t % 2 == 0, 1000.0, 2000.0, 3)
            r.update(cell=f"interaction/20v30/{policy}/self/complete/m0", aliens=30, policy=policy)
            records.append(r)
    table = interaction_table(list(summarize(records, seed=1).values()))
    for name in ("GUT (NC)", "QMIX-greedy", "GUT (PC)", "GUT (FC)", "rush", "nearest"):
        assert f"{name} WR" in table.header and f"{name} paper" in table.header
    row = dict(zip(table.header, table.rows[0], strict=True))
    assert row["rush paper"] == NO_PAPER_VALUE and row["nearest paper"] == NO_PAPER_VALUE
    assert row["nearest WR"] == NOT_RUN and row["GUT (NC) WR"] == NOT_RUN
    assert isinstance(row["rush WR"], Interval) and row["GUT (FC) paper"] == 0.70
    md = table.markdown()
    assert "| 20v30 |" in md and "–" in md and "not run" in md


# -- the paper's duplicated HP figure -------------------------------------------------------


def test_the_papers_hp_figure_is_a_byte_copy_of_the_per_kill_figure() -> None:
    for dup, twin in paper.DUPLICATE_FIGURES.items():
        assert (PACKAGED_FIGURES / dup).read_bytes() == (PACKAGED_FIGURES / twin).read_bytes()
    note = duplicate_note("explorer_average_hp_cost.png", PACKAGED_FIGURES)
    assert note is not None and "byte-identical to `kill_per_monster_hp_cost.png`" in note
    assert duplicate_note("kill_per_monster_hp_cost.png", PACKAGED_FIGURES) is None


def test_no_note_when_the_bytes_differ(tmp_path: Path) -> None:
    (tmp_path / "explorer_average_hp_cost.png").write_bytes(b"one")
    (tmp_path / "kill_per_monster_hp_cost.png").write_bytes(b"two")
    assert duplicate_note("explorer_average_hp_cost.png", tmp_path) is None


# -- figure labels ----------------------------------------------------------------------------


def test_every_box_label_carries_its_n() -> None:
    assert tick_labels([("Int.", [1.0, 2.0]), ("Int.+Unint.", [])]) == [
        "Int.\nn=2",
        "Int.+Unint.\nn=0",
    ]


def test_figure_notes_map_the_papers_labels() -> None:
    assert paper.PAPER_BOX_LABELS == {"QMIX_GUT": "gut-nc", "QMIX": "qmix-greedy", "GUT": "gut-fc"}
    assert set(paper.PAPER_BOX_LABELS.values()) <= set(registry.EXPLORER_POLICIES)
    note = paper.figure_note("interaction_hp_per_kill")
    assert "QMIX_GUT = GUT (NC)" in note and "GUT = GUT (FC)" in note
    assert "Int.+Unint." in paper.figure_note("mountains_hp_per_win")
    assert paper.figure_note("sweep_avg_hp") == ""


# -- markdown rendering ------------------------------------------------------------------------


def test_markdown_to_html() -> None:
    out = markdown_to_html(
        ["Intro with `code` and **bold**.", "", "### A title\n\nText <x>.\n| a | b |\n|---|---|"
         "\n| 1 | `c\\|d` |", "after"]
    )  # fmt: skip
    assert "<p>Intro with <code>code</code> and <b>bold</b>.</p>" in out
    assert "<h3>A title</h3>" in out and "<p>Text &lt;x&gt;.</p>" in out
    assert "<tr><th>a</th><th>b</th></tr>" in out and "<td><code>c|d</code></td>" in out
    assert "---" not in out and "<p>after</p>" in out
    assert inline("*em* a*b") == "<i>em</i> a*b"

"""``gutree decide``: output, --json round trip, errors (as main.py receives them)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from gutree.cli import decide
from gutree.domain.explore.gut.decision import ExploreDecision
from gutree.errors import ConfigError

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "summary.json"


def _app() -> typer.Typer:
    app = typer.Typer(add_completion=False)
    decide.register(app)

    @app.command("noop")
    def _noop() -> None:  # a second command keeps typer in multi-command mode
        """Nothing."""

    return app


def test_prints_matrices_equilibria_and_choices() -> None:
    result = CliRunner().invoke(_app(), ["decide", str(EXAMPLE)])
    assert result.exit_code == 0, result.output
    out = result.output
    for text in (
        "Level 1 'what'",
        "Level 2 'whom'",
        "Level 3 'how'",
        "payoff",
        "equilibrium",
        "decision: defend",
        "explorer 3: safety-unmet -> retreat",
    ):
        assert text in out


@pytest.mark.parametrize("rule", ["map", "greedy"])
def test_json_round_trips(rule: str) -> None:
    result = CliRunner().invoke(_app(), ["decide", str(EXAMPLE), "--json", "--rule", rule])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    (d,) = [ExploreDecision.from_dict(x) for x in data["decisions"]]
    assert d.to_dict() == data["decisions"][0]
    assert d.tree is not None and d.tree.rule == rule


def test_config_file_changes_the_decision(tmp_path: Path) -> None:
    cfg = tmp_path / "needs.yaml"
    cfg.write_text("needs:\n  utility_sign: plus\n")
    result = CliRunner().invoke(_app(), ["decide", str(EXAMPLE), "--json", "--config", str(cfg)])
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["decisions"][0]["groups"] == 3


def _error(argv: list[str]) -> BaseException:
    with pytest.raises((ValueError, OSError)) as info:
        _app()(args=argv, standalone_mode=False)
    return info.value


def test_bad_summary_is_a_one_line_value_error(tmp_path: Path) -> None:
    bad = tmp_path / "s.json"
    bad.write_text(json.dumps({"explorers": [{"id": 0, "x": 0, "y": 0, "hp": -5, "energy": 1}]}))
    err = _error(["decide", str(bad)])
    assert "summary.explorers.hp: must be finite and >= 0" in str(err)
    assert "\n" not in str(err)


def test_bad_options(tmp_path: Path) -> None:
    assert "--rule: must be one of" in str(_error(["decide", str(EXAMPLE), "--rule", "best"]))
    assert "--seed: rule 'sample' needs a seed" in str(
        _error(["decide", str(EXAMPLE), "--rule", "sample"])
    )
    cfg = tmp_path / "c.json"
    cfg.write_text('{"gama": 1}')
    err = _error(["decide", str(EXAMPLE), "--config", str(cfg)])
    assert isinstance(err, ConfigError) and "unknown key(s) ['gama']" in str(err)
    missing = _error(["decide", str(tmp_path / "missing.json")])
    assert isinstance(missing, ConfigError) and "SUMMARY: no such file" in str(missing)


def test_sample_is_seeded() -> None:
    a = CliRunner().invoke(
        _app(), ["decide", str(EXAMPLE), "--json", "--rule", "sample", "--seed", "4"]
    )
    b = CliRunner().invoke(
        _app(), ["decide", str(EXAMPLE), "--json", "--rule", "sample", "--seed", "4"]
    )
    assert a.exit_code == 0 and a.output == b.output


def test_usage_error_exit_code() -> None:
    result = CliRunner().invoke(_app(), ["decide"])
    assert result.exit_code == 2


@pytest.mark.parametrize("rule", ["map", "greedy"])
def test_the_json_output_fed_back_gives_the_same_output(rule: str, tmp_path: Path) -> None:
    """``--json`` prints a document that ``gutree decide`` reads again (its summaries):
    output -> input -> the same output, byte for byte."""
    first = CliRunner().invoke(_app(), ["decide", str(EXAMPLE), "--json", "--rule", rule])
    assert first.exit_code == 0, first.output
    out = tmp_path / "decisions.json"
    out.write_text(first.output)
    data = json.loads(first.output)
    assert data["format"] == "gutree-decisions/1" and len(data["summaries"]) == 1
    again = CliRunner().invoke(_app(), ["decide", str(out), "--json", "--rule", rule])
    assert again.exit_code == 0, again.output
    assert again.output == first.output
    text = CliRunner().invoke(_app(), ["decide", str(out)])
    assert text.exit_code == 0 and "GUT decision" in text.output


def test_a_decisions_document_with_an_unknown_key_is_refused(tmp_path: Path) -> None:
    doc = tmp_path / "d.json"
    doc.write_text(json.dumps({"format": "gutree-decisions/1", "summaries": [], "extra": 1}))
    result = CliRunner().invoke(_app(), ["decide", str(doc)])
    assert result.exit_code != 0
    assert "unknown key(s) ['extra'] in a gutree-decisions/1 document" in str(result.exception)

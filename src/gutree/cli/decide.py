"""``gutree decide SUMMARY.json``: the Explore GUT's decision for a knowledge summary.

Prints, for each summary in the file, each level's payoff matrix, equilibrium and chosen
strategies (``ExploreDecision.explain``), or with ``--json`` the JSON document
``{"format": "gutree-decisions/1", "summaries": [...], "decisions":
[ExploreDecision.to_dict(), ...]}``: ``ExploreDecision.from_dict`` reads each decision
back, and the document is itself a SUMMARY file (``gutree decide out.json`` decides its
summaries again: the same output, with the same rule and config). ``--config FILE``
(JSON, YAML or TOML) holds ``NeedsConfig`` keys, at the top level or under a ``needs``
table.
"""

from __future__ import annotations

import json
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import typer

from gutree.cli.paths import read_text
from gutree.errors import ConfigError
from gutree.needs.config import NeedsConfig


def load_needs_config(path: Path | None) -> NeedsConfig:
    """Read a NeedsConfig from a JSON, YAML or TOML file (None: the defaults)."""
    if path is None:
        return NeedsConfig()
    text = read_text("--config", Path(path))
    suffix = Path(path).suffix.lower()
    data: Any
    try:
        if suffix in (".yaml", ".yml"):
            import yaml

            data = yaml.safe_load(text)
        elif suffix == ".toml":
            data = tomllib.loads(text)
        else:
            data = json.loads(text)
    except Exception as exc:  # parser errors differ per format; report them in one line
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ConfigError(f"--config: cannot parse {path}: {first}") from exc
    if isinstance(data, dict) and set(data) == {"needs"}:
        data = data["needs"]
    if not isinstance(data, dict):
        raise ConfigError(f"--config: {path} must hold a table of NeedsConfig keys")
    return NeedsConfig.from_dict(data)


def check_summary_file(path: Path) -> None:
    """The summary file must be readable JSON (its fields are checked when it is loaded)."""
    try:
        json.loads(read_text("SUMMARY", path))
    except json.JSONDecodeError as exc:
        raise ConfigError(
            f"SUMMARY: {path} is not valid JSON ({exc.msg} at line {exc.lineno})"
        ) from None


def run_decide(
    summary: Path, rule: str, as_json: bool, config: Path | None, seed: int | None
) -> str:
    """The text ``gutree decide`` prints."""
    from gutree.domain.explore.gut.levels import decide_document, decide_explore
    from gutree.domain.explore.gut.summary import load_summaries

    if rule not in ("map", "greedy", "sample"):
        raise ValueError(f"--rule: must be one of map, greedy, sample, got {rule!r}")
    if rule == "sample" and seed is None:
        raise ValueError("--seed: rule 'sample' needs a seed")
    if rule != "sample" and seed is not None:
        raise ValueError(f"--seed: only --rule sample uses a seed, not --rule {rule}")
    if seed is not None and seed < 0:
        raise ValueError(f"--seed: must be >= 0, got {seed}")
    check_summary_file(summary)
    cfg = load_needs_config(config)
    summaries = load_summaries(summary)
    rng = None if seed is None else np.random.default_rng(np.random.SeedSequence(seed))
    if as_json:  # the replay page's explanations come from the same function
        return json.dumps(decide_document(summaries, cfg, rule=rule, rng=rng), indent=2)
    decisions = decide_explore(summaries, cfg, rule=rule, rng=rng)
    blocks = []
    for i, d in enumerate(decisions):
        head = f"== summary {i}: {summaries[i].n} explorer(s), {summaries[i].m} alien(s)"
        blocks.append(head + "\n" + d.explain())
    return "\n\n".join(blocks)


def register(app: typer.Typer) -> None:
    """Add the ``decide`` command to ``app``."""

    @app.command("decide")
    def decide(
        summary: Path = typer.Argument(
            ..., help="Knowledge summary JSON (docs/explore-gut.md), or a decide --json output."
        ),
        rule: str = typer.Option("map", "--rule", help="map, greedy or sample."),
        as_json: bool = typer.Option(
            False, "--json", help="Print the summaries and decisions as JSON (a SUMMARY file too)."
        ),
        config: Path | None = typer.Option(None, "--config", help="NeedsConfig file."),
        seed: int | None = typer.Option(None, "--seed", help="Seed for --rule sample."),
    ) -> None:
        """Decide with the Explore GUT for a knowledge summary."""
        typer.echo(run_decide(summary, rule, as_json, config, seed))

"""``gutree calibrate``: fit the world's free scales to the authors' records, evaluate
given scales (``--evaluate``) or scan the scales' whole box (``--scan K``), and print the
fit table or the scan (``docs/calibration.md``)."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from gutree.cli.paths import check_out_dir
from gutree.domain.explore.gut.models import check_decision_model
from gutree.errors import ConfigError
from gutree.experiments.backends import available_cores
from gutree.experiments.calibration.evaluate import DEFAULT_SEED, DEFAULT_TRIALS
from gutree.experiments.calibration.fit import (
    DEFAULT_BUDGET,
    DEFAULT_WORLD,
    CalibrationResult,
    evaluate_scales,
    fit_scales,
)
from gutree.experiments.calibration.optimise import Evaluation, OnEvaluation
from gutree.experiments.calibration.output import (
    format_result,
    format_scan,
    result_dict,
    scales_text,
    scan_dict,
    write_result,
    write_scan,
)
from gutree.experiments.calibration.scales import (
    FITTED_WORLDS,
    FittedWorld,
    changed_world,
    config_for,
    fitted_world,
    parse_fields,
    parse_scales,
    started_at,
)
from gutree.experiments.calibration.scan import ScanPoint, ScanResult, scan_scales
from gutree.experiments.seeds import MAX_ROOT_SEED


def _progress(budget: int) -> OnEvaluation:
    def line(e: Evaluation) -> None:
        typer.echo(f"evaluation {e.index}/{budget} ({e.stage}): {scales_text(e.scales)}  objective "
                   f"{e.objective:.3f}", err=True)  # fmt: skip

    return line


def _scan_progress(point: ScanPoint, total: int) -> None:
    typer.echo(f"scan point {point.index}/{total}: {scales_text(point.scales)}  objective "
               f"{point.table.objective:.3f}, {point.table.agree} agree", err=True)  # fmt: skip


def _scan(
    points: int, evaluate: str | None, budget: int | None, start: str | None, trials: int,
    seed: int, workers: int, model: str, world: FittedWorld, quiet: bool,
) -> ScanResult:  # fmt: skip
    for flag, given in (("--evaluate", evaluate), ("--budget", budget), ("--start", start)):
        if given is not None:
            raise ConfigError(f"{flag}: a scan evaluates the whole box, not with --scan")
    progress = None if quiet else _scan_progress
    return scan_scales(points, trials, seed, workers, decision_model=model, world=world,
                       on_point=progress)  # fmt: skip


def _seed(seed: int | None) -> int:
    if seed is None:
        return DEFAULT_SEED
    if not 0 <= seed <= MAX_ROOT_SEED:
        raise ConfigError(f"--seed: must be an integer in [0, {MAX_ROOT_SEED}], got {seed}")
    return seed


def _evaluate(
    text: str, budget: int | None, start: str | None, trials: int, seed: int, workers: int,
    model: str, world: FittedWorld,
) -> CalibrationResult:  # fmt: skip
    if budget is not None:
        raise ConfigError("--budget: only a fit uses a budget, not --evaluate")
    if start is not None:
        raise ConfigError("--start: only a fit starts somewhere, not --evaluate")
    values = parse_scales(text, world.scales)
    try:
        config_for(values, world.base(), world.scales)
    except ConfigError as exc:
        raise ConfigError(f"--evaluate: {exc}") from None
    return evaluate_scales(values, trials, seed, workers, decision_model=model, world=world)


def register(app: typer.Typer) -> None:
    """Add the ``calibrate`` command to ``app``."""

    @app.command("calibrate")
    def calibrate_command(
        trials: int = typer.Option(DEFAULT_TRIALS, "--trials", min=1, help="Trials per policy."),
        seed: int | None = typer.Option(
            None, "--seed", help=f"Root seed [default {DEFAULT_SEED}]."
        ),
        budget: int | None = typer.Option(
            None,
            "--budget",
            min=1,
            help=f"Candidate worlds a fit evaluates [default {DEFAULT_BUDGET}].",
        ),
        workers: int | None = typer.Option(None, "--workers", min=1, help="Worker processes."),
        evaluate: str | None = typer.Option(
            None,
            "--evaluate",
            help="Evaluate these scales, no fit: e.g. map_scale=0.7,step_length=0.075",
        ),
        start: str | None = typer.Option(
            None,
            "--start",
            help="Start the fit from these scales instead of today's defaults (a frozen "
            "fit is rerun from where it started): e.g. step_length=0.2693,attack_period=4",
        ),
        scan: int | None = typer.Option(
            None,
            "--scan",
            help="Scan the free scales' whole box, no fit: every integer scale's grid times "
            "this many evenly spaced values of each continuous scale (2-12).",
        ),
        out: Path | None = typer.Option(
            None,
            "--out",
            help="Write fit.csv, evaluations.csv, calibration.json here "
            "(a scan: scan.csv, scan_reach.csv, scan.json).",
        ),
        quiet: bool = typer.Option(False, "--quiet", help="No progress lines on stderr."),
        as_json: bool = typer.Option(False, "--json", help="Print the result as JSON on stdout."),
        decision_model: str = typer.Option(
            "paper",
            "--decision-model",
            help="How the GUT policies read their tree: "
            "paper, authors-code (the model that produced the authors' records).",
        ),
        world_name: str = typer.Option(
            DEFAULT_WORLD.name,
            "--world",
            help=f"The world whose free scales are fitted: {', '.join(FITTED_WORLDS)}.",
        ),
        changes: str | None = typer.Option(
            None,
            "--set",
            help="Change these fields of the world before its scales (an ablation): e.g. "
            "alien_guard=false,body_passes=0",
        ),
    ) -> None:
        """Fit the free scales on the reference cell (25v25) for gut-fc, qmix-greedy and
        gut-nc at once, with common random numbers; print the fit table."""
        root = _seed(seed)
        model = check_decision_model(decision_model, "--decision-model")
        world = fitted_world(world_name)
        if changes is not None:
            world = changed_world(world, parse_fields(changes, "--set"))
        out_dir = check_out_dir("--out", out) if out is not None else None
        n_workers = workers or available_cores()
        if scan is not None:
            found = _scan(scan, evaluate, budget, start, trials, root, n_workers, model, world,
                          quiet)  # fmt: skip
            if out_dir is not None:
                write_scan(found, out_dir)
            typer.echo(json.dumps(scan_dict(found), indent=2) if as_json else format_scan(found))
            return
        if evaluate is not None:
            result = _evaluate(evaluate, budget, start, trials, root, n_workers, model, world)
        else:
            scales = world.scales
            if start is not None:
                scales = started_at(parse_scales(start, scales, "--start"), scales)
            k = budget or DEFAULT_BUDGET
            progress = None if quiet else _progress(k)
            result = fit_scales(trials, root, k, n_workers, scales=scales,
                                on_evaluation=progress, decision_model=model,
                                world=world)  # fmt: skip
        if out_dir is not None:
            write_result(result, out_dir)
        typer.echo(json.dumps(result_dict(result), indent=2) if as_json else format_result(result))

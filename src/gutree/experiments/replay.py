"""Replays of one trial: the simulator's trace (same trial as the record) drawn by
``gutree.render``; and the replay of a trial stored in a run directory, checked against
its stored record (``gutree replay``)."""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from gutree.domain.explore import trace_trial
from gutree.errors import BackendUnavailableError, ConfigError, GutreeError
from gutree.experiments.runinfo import read_run_json
from gutree.experiments.seeds import trial_rng
from gutree.experiments.spec import TrialSpec, freeze_overrides
from gutree.experiments.store import LOG_NAME, read_log, record_key
from gutree.experiments.trial import Record, make_record, trial_parts
from gutree.render import render_replay as render_trace
from gutree.render.replay import require_ffmpeg

REPLAY_SUFFIXES = (".gif", ".mp4")
#: Spec fields a cell's trials share (``run.json`` ``configs[cell]["spec"]``).
SPEC_FIELDS = ("explorers", "aliens", "policy", "alien_policy", "info", "mountains")
#: Spec fields with a default (older run.json files lack them).
SPEC_DEFAULTS = {"decision_model": "paper"}


class ReplayMismatch(GutreeError):
    """A replayed trial's record differs from the stored one."""


def check_replay_path(path: Path) -> None:
    """A replay path must end in ``.gif`` or ``.mp4`` (and ``.mp4`` needs its writer)."""
    if path.suffix.lower() not in REPLAY_SUFFIXES:
        raise ConfigError(f"--render: must end in .gif or .mp4, got {path.name!r}")
    if path.suffix.lower() == ".mp4":
        try:
            require_ffmpeg()
        except BackendUnavailableError as exc:
            raise ConfigError(f"--render: {exc}") from None


def replay_trial(
    spec: TrialSpec, path: Path, trace_every: int = 20, fps: float = 12.0, max_frames: int = 300
) -> tuple[Path, Record]:
    """Play the spec's trial (the same one :func:`run_trial_record` plays: same config,
    policies and Generator) with a trace every ``trace_every`` ticks, write its replay
    with ``gutree.render.render_replay``; return the path and the traced trial's record."""
    check_replay_path(path)
    config, explorer_policy, alien_policy = trial_parts(spec)
    result, trace = trace_trial(
        config, explorer_policy, alien_policy, trial_rng(spec.seed), trace_every=trace_every
    )
    outcome = "won" if result.won else "lost"
    caption = (
        f"{spec.policy} vs {spec.alien_policy} aliens ({spec.info}), seed {spec.seed}: {outcome}"
    )
    written = render_trace(trace, path, fps=fps, max_frames=max_frames, caption=caption)
    return Path(written), make_record(spec, result.to_record())


def render_replay(
    spec: TrialSpec, path: Path, trace_every: int = 20, fps: float = 12.0, max_frames: int = 300
) -> Path:
    """:func:`replay_trial`, returning the path only."""
    return replay_trial(spec, path, trace_every, fps, max_frames)[0]


def _unknown_cell(cell: str, cells: list[str], out_dir: Path) -> ConfigError:
    close = difflib.get_close_matches(cell, cells, n=1, cutoff=0.6)
    hint = f"did you mean {close[0]!r}?" if close else f"its cells are listed in {out_dir}/run.json"
    return ConfigError(f"--cell: no cell {cell!r} in {out_dir} ({len(cells)} cells); {hint}")


def _ranges(values: list[int]) -> str:
    parts: list[str] = []
    for v in sorted(values):
        if parts and parts[-1].split("-")[-1] == str(v - 1):
            parts[-1] = parts[-1].split("-")[0] + f"-{v}"
        else:
            parts.append(str(v))
    return ", ".join(parts) if parts else "none"


def _spec_of(cell: str, trial: int, stored: Record, config: Mapping[str, Any] | None) -> TrialSpec:
    """The stored trial's spec: the cell's spec fields from ``run.json`` (or, for a run
    directory made before ``run.json`` held configs, the record's identity columns) and
    the recorded seed."""
    if config is not None and isinstance(config.get("spec"), Mapping):
        fields: Mapping[str, Any] = config["spec"]
        overrides = freeze_overrides(dict(fields.get("overrides") or {}))
    elif cell.count("/") == 5:  # no overrides in the cell id
        fields, overrides = stored, ()
    else:
        raise ConfigError(f"--cell: {cell!r} has overrides but run.json holds no configs")
    values: dict[str, Any] = {name: fields[name] for name in SPEC_FIELDS}
    values.update({k: fields.get(k, v) for k, v in SPEC_DEFAULTS.items()})
    return TrialSpec(
        cell=cell, trial=trial, seed=int(stored["seed"]), overrides=overrides, **values
    )


def stored_trial(out_dir: Path, cell: str, trial: int) -> tuple[TrialSpec, Record]:
    """The spec and the stored record of trial ``trial`` of ``cell`` in ``out_dir``."""
    run = read_run_json(out_dir)
    if run is None:
        raise ConfigError(f"DIR: {out_dir} holds no run.json (not a gutree run directory)")
    configs = run.get("configs") or {}
    cells = list(run.get("cells") or configs)
    if cell not in cells:
        raise _unknown_cell(cell, cells, out_dir)
    records = {record_key(r): r for r in read_log(out_dir / LOG_NAME)}
    stored = records.get((cell, trial))
    if stored is None:
        have = [t for c, t in records if c == cell]
        raise ConfigError(
            f"--trial: cell {cell!r} has no stored trial {trial}; stored trials: {_ranges(have)}"
        )
    return _spec_of(cell, trial, stored, configs.get(cell)), stored


def check_same(stored: Record, new: Record, what: str) -> None:
    """Raise :class:`ReplayMismatch` naming every column that differs."""
    diffs = [
        f"{k} (stored {stored.get(k, '<missing>')!r}, now {new.get(k, '<missing>')!r})"
        for k in dict.fromkeys([*stored, *new])
        if stored.get(k, ...) != new.get(k, ...)
    ]
    if diffs:
        raise ReplayMismatch(f"{what} differs from the stored record in: {'; '.join(diffs)}")

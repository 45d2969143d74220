"""Replays of one trial: the simulator's trace (same trial as the record) drawn by
``gutree.render``."""

from __future__ import annotations

from pathlib import Path

from gutree.domain.explore import trace_trial
from gutree.errors import BackendUnavailableError, ConfigError
from gutree.experiments.seeds import trial_rng
from gutree.experiments.spec import TrialSpec
from gutree.experiments.trial import trial_parts
from gutree.render import render_replay as render_trace
from gutree.render.replay import require_ffmpeg

REPLAY_SUFFIXES = (".gif", ".mp4")


def check_replay_path(path: Path) -> None:
    """A replay path must end in ``.gif`` or ``.mp4`` (and ``.mp4`` needs its writer)."""
    if path.suffix.lower() not in REPLAY_SUFFIXES:
        raise ConfigError(f"--render: must end in .gif or .mp4, got {path.name!r}")
    if path.suffix.lower() == ".mp4":
        try:
            require_ffmpeg()
        except BackendUnavailableError as exc:
            raise ConfigError(f"--render: {exc}") from None


def render_replay(
    spec: TrialSpec, path: Path, trace_every: int = 20, fps: float = 12.0, max_frames: int = 300
) -> Path:
    """Play the spec's trial (the same one :func:`run_trial_record` plays: same config,
    policies and Generator) with a trace every ``trace_every`` ticks, and write its replay
    with ``gutree.render.render_replay``."""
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
    return Path(written)

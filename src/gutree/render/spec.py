"""``render_spec``: run one experiment trial with a trace and write its replay.

The entry point ``gutree simulate --render FILE`` reaches through
``gutree.experiments.replay``. The trial is the one :func:`run_trial_record` plays: the
same config (the spec's overrides, team sizes and mountains), the same policies
(``gutree.policies.build_trial_policies``) and the same Generator (``trial_rng``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from gutree.domain.explore import ExploreConfig, trace_trial
from gutree.errors import GutreeError
from gutree.experiments.seeds import trial_rng
from gutree.experiments.spec import TrialSpec
from gutree.render.replay import render_replay


def spec_config(spec: TrialSpec) -> ExploreConfig:
    """The simulator config of a spec (as ``gutree.experiments.trial`` builds it)."""
    values: dict[str, Any] = dict(spec.overrides)
    values.setdefault("n_explorers", spec.explorers)
    values.setdefault("n_aliens", spec.aliens)
    values.setdefault("n_mountains", spec.mountains)
    return ExploreConfig.from_dict(values)


def render_spec(spec: TrialSpec, path: str | Path, trace_every: int = 20, fps: float = 12.0,
                max_frames: int = 300) -> Path:  # fmt: skip
    """Play the spec's trial with a trace every ``trace_every`` ticks; write the replay."""
    from gutree import policies

    builder = getattr(policies, "build_trial_policies", None)
    if builder is None:
        raise GutreeError("gutree.policies has no build_trial_policies(); cannot replay")
    config = spec_config(spec)
    explorer_policy, alien_policy = builder(spec.policy, spec.alien_policy, spec.info, config)
    result, trace = trace_trial(config, explorer_policy, alien_policy, trial_rng(spec.seed),
                                trace_every=trace_every)  # fmt: skip
    outcome = "won" if result.won else "lost"
    caption = f"{spec.policy} vs {spec.alien_policy} ({spec.info}), seed {spec.seed}, {outcome}"
    return render_replay(trace, path, fps=fps, max_frames=max_frames, caption=caption)


__all__ = ["render_spec", "spec_config"]

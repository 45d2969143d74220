"""``run.json``: what a run directory holds and the provenance of how it was made.

Keys (``docs/experiments.md``, "Provenance"):

- the run's identity, as given by the caller: ``kind``, ``root_seed``, ``trials``,
  ``cells`` (checked when a run is resumed);
- ``environment``: :func:`gutree.experiments.provenance.environment` of the latest
  invocation (gutree version, commit and dirty flag, package versions, Python, platform);
- ``configs``: the full configuration of every cell
  (:func:`gutree.experiments.provenance.cell_configs`);
- ``started_at`` (first invocation) and ``ended_at`` (last), UTC;
- ``invocations``: one entry per command that worked on the directory (times, trials run
  and skipped, whether it was interrupted, gutree version and commit);
- ``trial_wall_time_s``: ``{cell: {trial: seconds}}``, each trial's wall time in its
  worker. Kept out of the records, so that records stay a pure function of the specs and
  byte-identical across twin runs. A trial finished by a run killed with SIGKILL may have
  none (the file is rewritten about every 10 s, at the end, and on Ctrl-C).
"""

from __future__ import annotations

import json
import statistics
import time
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from gutree.errors import GutreeError
from gutree.experiments.provenance import cell_configs, environment, utc_now
from gutree.experiments.spec import TrialSpec
from gutree.experiments.store import MANIFEST_NAME, write_atomic

#: ``run.json`` is rewritten at most this often (seconds) while trials finish.
FLUSH_SECONDS = 10.0


def read_run_json(out_dir: Path) -> dict[str, Any] | None:
    """The ``run.json`` of ``out_dir`` (``None`` when there is none)."""
    path = Path(out_dir) / MANIFEST_NAME
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise GutreeError(f"{path}: not a valid run.json ({exc})") from exc
    if not isinstance(data, dict):
        raise GutreeError(f"{path}: not a valid run.json (not a JSON object)")
    return data


class RunInfo:
    """The ``run.json`` of one invocation, merged with what earlier ones recorded."""

    def __init__(
        self, out_dir: Path, identity: Mapping[str, Any], specs: Sequence[TrialSpec]
    ) -> None:
        self.path = Path(out_dir) / MANIFEST_NAME
        old = read_run_json(Path(out_dir)) or {}
        env = environment()
        self._invocation: dict[str, Any] = {
            "started_at": utc_now(),
            "ended_at": None,
            "gutree_version": env["gutree"]["version"],
            "commit": env["gutree"]["commit"],
            "dirty": env["gutree"]["dirty"],
        }
        self._times: dict[str, dict[str, float]] = {
            str(c): {str(t): float(s) for t, s in trials.items()}
            for c, trials in dict(old.get("trial_wall_time_s") or {}).items()
        }
        self.data: dict[str, Any] = {
            **identity,
            "environment": env,
            "configs": cell_configs(specs),
            "started_at": old.get("started_at") or self._invocation["started_at"],
            "ended_at": None,
            "invocations": [*list(old.get("invocations") or []), self._invocation],
            "trial_wall_time_s": self._times,
        }
        self._flushed = time.perf_counter()

    def add_times(self, times: Iterable[tuple[str, int, float]]) -> None:
        """Record ``(cell, trial, seconds)`` wall times."""
        for cell, trial, seconds in times:
            self._times.setdefault(cell, {})[str(trial)] = round(seconds, 6)

    def write(self) -> None:
        """Write ``run.json`` atomically."""
        text = json.dumps(self.data, indent=2, allow_nan=False) + "\n"
        write_atomic(self.path, text.encode("utf-8"))
        self._flushed = time.perf_counter()

    def maybe_write(self) -> None:
        """Write when the last write is :data:`FLUSH_SECONDS` old."""
        if time.perf_counter() - self._flushed >= FLUSH_SECONDS:
            self.write()

    def finish(self, ran: int, skipped: int, seconds: float, interrupted: bool) -> None:
        """Stamp the end of this invocation and write."""
        now = utc_now()
        self._invocation.update(
            ended_at=now,
            ran=ran,
            skipped=skipped,
            seconds=round(seconds, 3),
            interrupted=interrupted,
        )
        self.data["ended_at"] = now
        self.write()


def _gutree_line(env: Mapping[str, Any]) -> str:
    gut = env.get("gutree") or {}
    if gut.get("commit"):
        state = "dirty tree" if gut.get("dirty") else "clean tree"
        where = f"commit {gut['commit']} ({state})"
    else:
        where = "not a git checkout"
    return f"gutree {gut.get('version', '?')}, {where}"


def _platform_line(env: Mapping[str, Any]) -> str:
    packages = env.get("packages") or {}
    versions = ", ".join(f"{k} {v or 'not installed'}" for k, v in packages.items())
    return f"Python {env.get('python', '?')} on {env.get('platform', '?')}; {versions}"


def _times_line(run: Mapping[str, Any]) -> str:
    times = sorted(
        float(s)
        for trials in (run.get("trial_wall_time_s") or {}).values()
        for s in trials.values()
    )
    if not times:
        return "Trial wall times: none recorded"
    return (
        f"Trial wall times ({len(times)} trials, in run.json): total {sum(times):.1f} s, "
        f"median {statistics.median(times):.3f} s, max {times[-1]:.3f} s"
    )


def footer_lines(run: Mapping[str, Any] | None) -> list[str]:
    """The report's provenance footer, from a ``run.json`` (``None``: there is none)."""
    if run is None:
        return ["No run.json in this directory: provenance unknown."]
    env = run.get("environment") or {}
    invocations = run.get("invocations") or []
    ended = run.get("ended_at") or "not recorded (the last invocation did not finish)"
    lines = [
        _gutree_line(env),
        _platform_line(env),
        f"Started {run.get('started_at') or '?'}, ended {ended} (UTC); "
        f"{len(invocations)} invocation(s) worked on this directory",
        _times_line(run),
        "The full configuration of every cell (world, needs, policies and their options) "
        "is in run.json.",
    ]
    commits = {i.get("commit") for i in invocations if i.get("commit")}
    if len(commits) > 1:
        lines.append(f"Note: the trials were run by {len(commits)} different gutree commits.")
    return lines

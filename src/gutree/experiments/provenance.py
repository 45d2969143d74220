"""Provenance of a run, recorded in ``run.json``: versions, commit, platform, configs, times.

:func:`environment` is what shaped the results besides the specs: gutree's version and git
commit (with a dirty flag; ``None`` when gutree is not imported from a git checkout, found
without the network), the versions of the packages that shape results, Python and the
platform. :func:`cell_configs` is the full configuration of every cell: the spec fields
(to replay a trial), the world (``ExploreConfig``: its ``world`` names the declared world
it was made from, and ``explore_differences`` lists every value that differs from that
world), and the explorer and alien policies with every option, their information model
and ``NeedsConfig`` included.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import importlib.metadata
import math
import platform
import subprocess
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from gutree.errors import GutreeError
from gutree.experiments.spec import TrialSpec

#: Packages whose versions can change results (besides gutree itself).
RESULT_PACKAGES: tuple[str, ...] = ("numpy", "numba", "scipy", "highspy", "pettingzoo")
#: Seconds a ``git`` query may take before it is given up.
GIT_TIMEOUT = 5.0

#: A policy's ``needs_config`` equal to the cell's ``needs`` is recorded as this string.
SAME_NEEDS = "same as needs"

PACKAGE_DIR = Path(__file__).resolve().parents[1]


def utc_now() -> str:
    """The current UTC time, ISO 8601 with seconds (``2024-05-01T12:00:00+00:00``)."""
    return _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")


def gutree_version() -> str:
    """gutree's version (``gutree.__version__``)."""
    from gutree import __version__

    return __version__


def package_version(name: str) -> str | None:
    """The installed version of ``name``, ``None`` when it is not installed."""
    try:
        return importlib.metadata.version(name)
    except importlib.metadata.PackageNotFoundError:
        return None


def _git(args: list[str], cwd: Path) -> str | None:
    try:
        done = subprocess.run(
            ["git", *args],
            cwd=cwd,
            capture_output=True,
            text=True,
            timeout=GIT_TIMEOUT,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def git_state(package_dir: Path = PACKAGE_DIR) -> dict[str, Any]:
    """``{"commit": sha, "dirty": bool}`` of the checkout gutree is imported from.

    Both are ``None`` (with ``"git": "not a git checkout"``) when ``git`` is missing, the
    directory is not in a work tree, or gutree's own files are not tracked there (an
    installed copy inside some other repository).
    """
    none: dict[str, Any] = {"commit": None, "dirty": None, "git": "not a git checkout"}
    if not package_dir.is_dir():
        return none
    if _git(["ls-files", "--error-unmatch", "__init__.py"], package_dir) is None:
        return none
    commit = _git(["rev-parse", "HEAD"], package_dir)
    status = _git(["status", "--porcelain", "--untracked-files=no"], package_dir)
    if commit is None or status is None:
        return none
    return {"commit": commit, "dirty": status != ""}


def environment() -> dict[str, Any]:
    """gutree's version and commit, the result-shaping packages, Python and the platform."""
    return {
        "gutree": {"version": gutree_version(), **git_state()},
        "packages": {name: package_version(name) for name in RESULT_PACKAGES},
        "python": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "platform": platform.platform(),
        "machine": platform.machine(),
        "argv": list(sys.argv),
    }


def describe(value: Any) -> Any:
    """A JSON-ready description of a config or policy object, every option included.

    Objects with ``to_dict`` (the frozen configs) use it; other dataclasses become
    ``{"type": class name, field: value, ...}``; sequences become lists; a non-finite float
    becomes its string (``"inf"``); anything else its ``repr``.
    """
    if value is None or isinstance(value, bool | int | str):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else str(value)
    to_dict = getattr(value, "to_dict", None)
    if callable(to_dict) and not isinstance(value, type):
        return describe(to_dict())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        out: dict[str, Any] = {"type": type(value).__name__}
        for f in dataclasses.fields(value):
            if f.init:
                out[f.name] = describe(getattr(value, f.name))
        return out
    if isinstance(value, Mapping):
        return {str(k): describe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [describe(v) for v in value]
    tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
    if callable(tolist):
        return describe(tolist())
    return {"type": type(value).__name__, "repr": repr(value)}


def spec_fields(spec: TrialSpec) -> dict[str, Any]:
    """The spec fields shared by a cell's trials (what a replay needs besides the seed)."""
    return {
        "explorers": spec.explorers,
        "aliens": spec.aliens,
        "policy": spec.policy,
        "alien_policy": spec.alien_policy,
        "info": spec.info,
        "mountains": spec.mountains,
        "decision_model": spec.decision_model,
        "overrides": dict(spec.overrides),
    }


def cell_config(spec: TrialSpec) -> dict[str, Any]:
    """The full configuration of ``spec``'s cell (module docstring).

    A part that cannot be built (a name only a test's fake trial function knows) is
    recorded as ``{"error": message}`` instead.
    """
    from gutree.experiments.trial import spec_config, trial_parts

    out: dict[str, Any] = {"spec": spec_fields(spec)}
    try:
        config = spec_config(spec)
        out["explore"] = describe(config)
        out["explore_differences"] = describe(config.differences())
    except (ValueError, GutreeError) as exc:
        out["explore"] = {"error": str(exc)}
    try:
        _, explorer_policy, alien_policy = trial_parts(spec)
    except (ValueError, GutreeError) as exc:
        out["explorer_policy"] = out["alien_policy"] = {"error": str(exc)}
        return out
    needs = getattr(explorer_policy, "needs_config", None)
    out["needs"] = describe(needs) if needs is not None else None
    for key, name, policy in (
        ("explorer_policy", spec.policy, explorer_policy),
        ("alien_policy", spec.alien_policy, alien_policy),
    ):
        described = {"name": name, **_as_dict(describe(policy))}
        if needs is not None and described.get("needs_config") == out["needs"]:
            described["needs_config"] = SAME_NEEDS
        out[key] = described
    return out


def _as_dict(value: Any) -> dict[str, Any]:
    return value if isinstance(value, dict) else {"value": value}


def cell_configs(specs: Iterable[TrialSpec]) -> dict[str, dict[str, Any]]:
    """``{cell id: cell_config}`` over the cells of ``specs`` (first spec of each)."""
    out: dict[str, dict[str, Any]] = {}
    for spec in specs:
        if spec.cell not in out:
            out[spec.cell] = cell_config(spec)
    return out

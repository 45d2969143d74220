"""Trial functions for the pool tests: which process ran a trial, and one that fails."""

from __future__ import annotations

import os
from typing import Any

from gutree.experiments.spec import TrialSpec


def pid_record(spec: TrialSpec) -> dict[str, Any]:
    """The spec's key and the id of the process that ran it."""
    return {"cell": spec.cell, "trial": spec.trial, "pid": os.getpid()}


def failing_record(spec: TrialSpec) -> dict[str, Any]:
    """Raises on trial 1 (a trial function's bug, seen by the run)."""
    if spec.trial == 1:
        raise RuntimeError("trial 1 fails")
    return pid_record(spec)

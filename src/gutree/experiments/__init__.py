"""Experiments: trial specs, seeds, backends, records, statistics, tables, figures, reports.

The trial function is a single seam: :func:`gutree.experiments.trial.run_trial_record`
maps a frozen :class:`~gutree.experiments.spec.TrialSpec` to one record row, as a pure
function of the spec, so every backend (in-process, local processes, Ray) gives identical
records. See ``docs/experiments.md``.
"""

from __future__ import annotations

from gutree.experiments.grids import paper_cells, sweep_cells
from gutree.experiments.spec import Cell, TrialSpec, expand_specs

__all__ = ["Cell", "TrialSpec", "expand_specs", "paper_cells", "sweep_cells"]

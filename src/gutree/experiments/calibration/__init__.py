"""A calibration you can rerun: the world's free scales fitted to the authors' records.

``gutree calibrate`` (``docs/calibration.md``): the authors' trials of the reference cell
(:mod:`.reference`), the objective with its floored standard errors (:mod:`.objective`),
the declared table of free scales (:mod:`.scales`), the trials of a candidate world with
common random numbers (:mod:`.evaluate`), the optimiser (:mod:`.optimise`), the run
(:mod:`.fit`) and its outputs (:mod:`.output`).
"""

from gutree.experiments.calibration.fit import CalibrationResult, evaluate_scales, fit_scales
from gutree.experiments.calibration.objective import STATISTICS, FitTable, fit_table
from gutree.experiments.calibration.scales import FREE_SCALES, LAYOUT, FreeScale, config_for

__all__ = [
    "FREE_SCALES",
    "LAYOUT",
    "STATISTICS",
    "CalibrationResult",
    "FitTable",
    "FreeScale",
    "config_for",
    "evaluate_scales",
    "fit_scales",
    "fit_table",
]

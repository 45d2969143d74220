"""``python -m gutree.experiments.calibrate [ARGS]``: the same as ``gutree calibrate ARGS``.

The calibration itself lives in :mod:`gutree.experiments.calibration`
(``docs/calibration.md``). ``LAYOUT``, ``AFTER`` and :func:`scaled` stay here for the
code that names today's calibrated scales.
"""

from __future__ import annotations

import sys

from gutree.experiments.calibration.scales import FREE_SCALES, LAYOUT, overrides_for

__all__ = ["AFTER", "LAYOUT", "main", "scaled"]

#: Today's free scales (map scale, step length, attack period): the ExploreConfig defaults.
AFTER = (0.7, 0.075, 8)


def scaled(map_scale: float, step_length: float, attack_period: int) -> dict[str, float | int]:
    """The free-scale fields of ExploreConfig for one candidate."""
    values = {"map_scale": map_scale, "step_length": step_length, "attack_period": attack_period}
    return overrides_for(values, [s for s in FREE_SCALES if s.name in values])


def main(argv: list[str] | None = None) -> int:
    """Run ``gutree calibrate`` with ``argv`` (default ``sys.argv[1:]``)."""
    from gutree.cli.main import main as cli_main

    return cli_main(["calibrate", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())

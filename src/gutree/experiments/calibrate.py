"""``python -m gutree.experiments.calibrate [ARGS]``: the same as ``gutree calibrate ARGS``.

The calibration itself lives in :mod:`gutree.experiments.calibration`
(``docs/calibration.md``).
"""

from __future__ import annotations

import sys

__all__ = ["main"]


def main(argv: list[str] | None = None) -> int:
    """Run ``gutree calibrate`` with ``argv`` (default ``sys.argv[1:]``)."""
    from gutree.cli.main import main as cli_main

    return cli_main(["calibrate", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())

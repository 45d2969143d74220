"""Make the fake trial fixture module (``experiments_fake_trial``) importable.

It is imported by name in this process and, through ``GUTREE_TRIAL_FN``, in spawned
worker processes and subprocesses (which inherit ``sys.path`` / ``PYTHONPATH``).
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = str(Path(__file__).resolve().parent)
if HERE not in sys.path:
    sys.path.insert(0, HERE)

"""Makes ``browser`` (the headless Chromium of the page tests) importable (pytest runs in
importlib mode)."""

from __future__ import annotations

import sys
from pathlib import Path

HERE = str(Path(__file__).parent)
if HERE not in sys.path:
    sys.path.insert(0, HERE)

"""Helpers shared by the tests (a package: ``pytest`` puts ``tests/`` on the import path,
``pythonpath`` in ``pyproject.toml``), never collected as tests themselves.

- :mod:`.cli`: run ``gutree`` in-process, the fake-trials fixture, the one-line error check;
- :mod:`.fake_trial`, :mod:`.sim_trial`: trial functions for the experiments' tests;
- :mod:`.kill_run`: the subprocess body of the SIGKILL test;
- :mod:`.crafted`, :mod:`.crafted_retreat`: hand-placed simulator worlds;
- :mod:`.reference_allpairs`, :mod:`.reference_dense`: the old all-pairs / dense code the
  grid and the sparse graphs are checked against;
- :mod:`.browser`: the headless Debian Chromium of the replay page's tests (Playwright);
- :mod:`.golden`: the golden cases (``PYTHONPATH=tests python -m helpers.golden`` rewrites
  the records; ``make golden``).

A subprocess that imports them needs :data:`TESTS` on its ``PYTHONPATH``.
"""

from __future__ import annotations

from pathlib import Path

#: The tests' root directory (what ``pythonpath`` adds to the import path).
TESTS = Path(__file__).resolve().parents[1]

"""Seeds: every trial's seed derived from one root seed.

``trial_seed(root, cell_id, trial)`` builds ``SeedSequence(root, spawn_key=(h(cell_id),
trial))`` where ``h`` is the first 32 bits of the SHA-256 of the cell id, and draws one
63-bit integer from it. The seed depends only on (root, cell id, trial): never on the
number of workers, the order of execution, or which other cells are in the grid. The
integer is recorded in the ``seed`` column; a trial is rerun exactly with
``numpy.random.default_rng(seed)`` (what :func:`trial_rng` returns).
"""

from __future__ import annotations

import hashlib
import numbers

import numpy as np

from gutree.errors import ConfigError

MAX_ROOT_SEED = 2**63 - 1


def cell_key(cell_id: str) -> int:
    """A stable 32-bit integer from a cell id (SHA-256, not Python's salted ``hash``)."""
    return int.from_bytes(hashlib.sha256(cell_id.encode("utf-8")).digest()[:4], "big")


def check_root_seed(root_seed: int) -> int:
    """Validate a root seed: an integer (Python or numpy, not bool) in [0, 2**63 - 1]."""
    if isinstance(root_seed, bool | np.bool_) or not isinstance(root_seed, numbers.Integral):
        raise ConfigError(f"seed: must be an integer in [0, {MAX_ROOT_SEED}], got {root_seed!r}")
    seed = int(root_seed)
    if not 0 <= seed <= MAX_ROOT_SEED:
        raise ConfigError(f"seed: must be in [0, {MAX_ROOT_SEED}], got {seed}")
    return seed


def trial_seed(root_seed: int, cell_id: str, trial: int) -> int:
    """The integer seed of one trial (in [0, 2**63))."""
    check_root_seed(root_seed)
    if trial < 0:
        raise ConfigError(f"trial: must be >= 0, got {trial}")
    ss = np.random.SeedSequence(root_seed, spawn_key=(cell_key(cell_id), trial))
    hi, lo = (int(x) for x in ss.generate_state(2, dtype=np.uint32))
    return ((hi << 32) | lo) & MAX_ROOT_SEED


def trial_rng(seed: int) -> np.random.Generator:
    """The trial's one Generator, from its recorded integer seed."""
    return np.random.default_rng(np.random.SeedSequence(seed))

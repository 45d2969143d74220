"""Codes shared by every part of the Explore domain: formations, movements, alien modes,
sides, and the array types of the state, views and orders.

Each code is defined here once; the simulator, the GUT, the env, the policies and the
renderer import it. ``*_NAMES[code]`` is a code's name in records and messages.
"""

# jit-folded: compiled code folds these values in (gutree._jit keys its cache on this file)
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]

#: Formation codes (explorers; aliens always hold PATROL = "no formation").
PATROL, ATTACK, DEFEND, CIRCLE = 0, 1, 2, 3
FORMATION_NAMES = ("patrol", "attack", "defend", "circle")
#: Movement codes of the explorers' orders.
ADVANCE, RETREAT, HOLD = 0, 1, 2
MOVE_NAMES = ("advance", "retreat", "hold")
#: Alien modes (paper, level 3 column strategies).
INDEPENDENT, DEPENDENT = 0, 1
MODE_NAMES = ("independent", "dependent")
#: Side codes.
EXPLORER, ALIEN = 0, 1

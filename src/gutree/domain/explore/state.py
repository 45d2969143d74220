"""Deprecated path (gutree 0.2): moved to codes and sim.state."""

from gutree.domain.explore._moved import moved

moved(__name__, "gutree.domain.explore.codes", "gutree.domain.explore.sim.state")

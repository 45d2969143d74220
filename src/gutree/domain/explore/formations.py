"""Deprecated path (gutree 0.2): moved to sim.rules.formations."""

from gutree.domain.explore._moved import moved

moved(__name__, "gutree.domain.explore.sim.rules.formations")

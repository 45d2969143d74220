"""Deprecated path (gutree 0.2): moved to gut.features."""

from gutree.domain.explore._moved import moved

moved(__name__, "gutree.domain.explore.gut.features")

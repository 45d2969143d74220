"""The domain-free Game-theoretic Utility Tree (GUT).

A GUT is a sequence of :class:`Level` s; each unit of a level is a zero-sum game (game
module) whose equilibrium gives the probabilities of its situations (CP module); the
decision rules ``map``, ``greedy`` and ``sample`` pick a path. See ``docs/tree.md``.
"""

from gutree.tree.check import check_tree
from gutree.tree.cp import path_probability, situation_probabilities
from gutree.tree.decision import Decision, LevelStep
from gutree.tree.evaluate import LevelSolution
from gutree.tree.gut import GUT, RULES, batch_size_of
from gutree.tree.joint import JointDistribution, JointPath, joint_distribution
from gutree.tree.level import Level, UtilityFunction, constant_utility
from gutree.tree.rules import TIE_RTOL
from gutree.tree.structure import node_count_formula

__all__ = [
    "GUT",
    "RULES",
    "TIE_RTOL",
    "Decision",
    "JointDistribution",
    "JointPath",
    "Level",
    "LevelSolution",
    "LevelStep",
    "UtilityFunction",
    "batch_size_of",
    "check_tree",
    "constant_utility",
    "joint_distribution",
    "node_count_formula",
    "path_probability",
    "situation_probabilities",
]

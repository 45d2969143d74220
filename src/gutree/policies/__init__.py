"""The paper's explorer policies, alien policies and information models (docs/policies.md).

Explorer policies: ``gut-nc`` (:class:`GutNC`), ``qmix-greedy`` (:class:`QmixGreedy`),
``gut-pc`` (:class:`GutPC`), ``gut-fc`` (:class:`GutFC`). Alien policies: ``self``
(:class:`~gutree.domain.explore.baselines.SelfInterestedAliens`), ``qmix-greedy``
(:class:`QmixGreedyAliens`). Information models: ``complete``, ``linear``, ``poly``,
``learned``. Build them by name with :func:`make_explorer_policy`,
:func:`make_alien_policy` and :func:`make_info_model`; add one with
:func:`register_explorer_policy` / :func:`register_alien_policy`; check any policy against
the contract with :func:`check_explorer_policy` / :func:`check_alien_policy`.
"""

from gutree.policies.aliens import QmixGreedyAliens
from gutree.policies.checker import (
    PolicyCheckError,
    PolicyReport,
    check_alien_policy,
    check_explorer_policy,
)
from gutree.policies.gut_fc import GutFC
from gutree.policies.gut_nc import GutNC
from gutree.policies.gut_pc import GutPC
from gutree.policies.info import AlienEstimates, CompleteInfo, InfoModel, PaperRegressor
from gutree.policies.learned import LearnedRegressor
from gutree.policies.qmix_greedy import QmixGreedy
from gutree.policies.registry import (
    ALIEN_POLICIES,
    EXPLORER_POLICIES,
    INFO_MODELS,
    make_alien_policy,
    make_explorer_policy,
    make_info_model,
    register_alien_policy,
    register_explorer_policy,
    unregister_policy,
)

__all__ = [
    "ALIEN_POLICIES",
    "EXPLORER_POLICIES",
    "INFO_MODELS",
    "AlienEstimates",
    "CompleteInfo",
    "GutFC",
    "GutNC",
    "GutPC",
    "InfoModel",
    "LearnedRegressor",
    "PaperRegressor",
    "PolicyCheckError",
    "PolicyReport",
    "QmixGreedy",
    "QmixGreedyAliens",
    "check_alien_policy",
    "check_explorer_policy",
    "make_alien_policy",
    "make_explorer_policy",
    "make_info_model",
    "register_alien_policy",
    "register_explorer_policy",
    "unregister_policy",
]

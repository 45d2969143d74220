"""The paper's explorer policies, alien policies and information models (docs/policies.md).

Explorer policies: ``gut-nc`` (:class:`GutNC`), ``qmix-greedy`` (:class:`QmixGreedy`),
``gut-pc`` (:class:`GutPC`), ``gut-fc`` (:class:`GutFC`). Alien policies: ``self``
(:class:`~gutree.domain.explore.policy.SelfInterestedAliens`), ``qmix-greedy``
(:class:`QmixGreedyAliens`). Information models: ``complete``, ``linear``, ``poly``,
``learned``. Build them by name with :func:`make_explorer_policy`,
:func:`make_alien_policy` and :func:`make_info_model`.
"""

from gutree.policies.aliens import QmixGreedyAliens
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
    "QmixGreedy",
    "QmixGreedyAliens",
    "make_alien_policy",
    "make_explorer_policy",
    "make_info_model",
]

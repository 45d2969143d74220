"""The Explore domain as a PettingZoo env (``parallel_env``, ``env``, ``raw_env``): the env
class (:mod:`parallel`), its spaces and configuration (:mod:`spaces`) and its compiled
observation and order helpers (:mod:`observations`)."""

from gutree.domain.explore.env.parallel import ExploreParallelEnv, env, parallel_env, raw_env

__all__ = ["ExploreParallelEnv", "env", "parallel_env", "raw_env"]

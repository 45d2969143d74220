"""The shipped policy checker: every registered policy passes; broken ones are named."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import AlienOrders, ExplorerOrders, NearestExplorers
from gutree.policies import (
    ALIEN_POLICIES,
    EXPLORER_POLICIES,
    PolicyCheckError,
    check_alien_policy,
    check_explorer_policy,
    make_alien_policy,
    make_explorer_policy,
)
from gutree.policies.checker import CHECK_WORLDS


@pytest.mark.slow
@pytest.mark.parametrize("name", list(EXPLORER_POLICIES))
def test_every_registered_explorer_policy_passes(name: str) -> None:
    report = check_explorer_policy(make_explorer_policy(name), seed=3)
    assert report.name == name and report.decisions >= 1
    assert all(r.policy == name for r in report.results)


@pytest.mark.parametrize("name", list(ALIEN_POLICIES))
def test_every_registered_alien_policy_passes(name: str) -> None:
    report = check_alien_policy(make_alien_policy(name), seed=3)
    assert report.name == name and report.decisions >= 1


def test_the_conftest_policy_is_checked_too(test_policy: str) -> None:
    assert check_explorer_policy(make_explorer_policy(test_policy)).name == test_policy


class _Broken:
    """The nearest baseline with one fault switched on."""

    name = "broken"

    def __init__(self, fault: str) -> None:
        self.fault = fault
        self.resets = 0
        self.inner = NearestExplorers()

    def reset(self, config, rng):  # type: ignore[no-untyped-def]
        self.resets += 1  # a state that outlives the trial (the fault "stateful" uses it)
        self.inner.reset(config, rng)

    def decide(self, view, rng):  # type: ignore[no-untyped-def]
        orders = self.inner.decide(view, rng)
        if self.fault == "type":
            return {"target": orders.target}
        if self.fault == "range":
            return ExplorerOrders(orders.formation, orders.target, orders.group + 5,
                                  orders.comm_rounds, orders.move)  # fmt: skip
        if self.fault == "unseen":
            unseen = np.flatnonzero(~np.asarray(view.alien_alive))
            target = np.where(view.alive, unseen[0] if unseen.size else -1, -1)
            return ExplorerOrders(orders.formation, target.astype(np.int64), orders.group,
                                  orders.comm_rounds, orders.move)  # fmt: skip
        if self.fault == "raises":
            raise RuntimeError("boom")
        if self.fault == "stateful":
            comm = orders.comm_rounds + (self.resets > len(CHECK_WORLDS))
            return ExplorerOrders(orders.formation, orders.target, orders.group, comm,
                                  orders.move)  # fmt: skip
        return orders


@pytest.mark.parametrize(
    ("fault", "start"),
    [
        ("type", "check_orders: decision 0: must return ExplorerOrders, got dict (trial 0"),
        ("range", "check_orders: decision 0: ExplorerOrders.group: values must be in [0, 2]"),
        ("unseen", "check_orders: decision 0: explorer 0 targets alien 0, which the view does "
                   "not show alive (trial 0"),
        ("raises", "check_orders: decision 0 raised RuntimeError: boom (trial 0, seed 0"),
        ("stateful", "check_determinism: 'broken' gave different orders or results from the "
                     "same seed 0"),
    ],
)  # fmt: skip
def test_a_broken_policy_is_named(fault: str, start: str) -> None:
    with pytest.raises(PolicyCheckError) as err:
        check_explorer_policy(_Broken(fault), seed=0)  # type: ignore[arg-type]
    assert str(err.value).startswith(start)


def test_an_object_that_is_no_policy_is_refused() -> None:
    with pytest.raises(PolicyCheckError, match=r"^check_protocol: int does not implement "
                       r"ExplorerPolicy \(name, reset, decide\)$"):  # fmt: skip
        check_explorer_policy(3)  # type: ignore[arg-type]


def test_an_alien_policy_returning_explorer_orders_is_refused() -> None:
    class Wrong:
        name = "wrong"

        def reset(self, config, rng):  # type: ignore[no-untyped-def]
            pass

        def decide(self, view, rng):  # type: ignore[no-untyped-def]
            return ExplorerOrders.patrol(3)

    with pytest.raises(PolicyCheckError, match="must return AlienOrders, got ExplorerOrders"):
        check_alien_policy(Wrong())  # type: ignore[arg-type]
    assert AlienOrders  # the type the message names

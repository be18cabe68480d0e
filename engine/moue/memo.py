"""Memoising results derived from KB objects (compiled tables, symbol sets, plans).

KB models are frozen, so anything derived from one can be kept for as long as the object lives. The
memo is keyed by the objects' ids, and a hit also checks that they are the same objects, because Python
reuses the id of a freed object: the one place that rule is written down.
"""

from __future__ import annotations

from operator import is_
from typing import Any, Callable, Hashable


def memo(store: dict, owners: tuple, key: Hashable, make: Callable[[], Any], limit: int = 100_000) -> Any:
    """store[(ids of owners, key)], made by make() on a miss or when an owner is not the same object."""
    if len(owners) == 1:                       # the usual case, on every pass of every sentence
        owner = owners[0]
        slot = ((id(owner),), key)
        hit = store.get(slot)
        if hit is not None and hit[0][0] is owner:
            return hit[1]
    else:
        slot = (tuple(map(id, owners)), key)
        hit = store.get(slot)
        if hit is not None and all(map(is_, hit[0], owners)):
            return hit[1]
    value = make()
    if len(store) < limit:
        store[slot] = (owners, value)
    return value

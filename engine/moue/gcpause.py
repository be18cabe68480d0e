"""Python's cyclic garbage collector paused while a knowledge base is built.

Building a KB allocates some 150,000 small objects (the viseme tables' targets, the parsed YAML, the
models) and frees almost none: each 700 allocations start a collection, and the older generations'
collections walk every object made so far, which found no garbage and cost a first `moue validate` 0.3-0.7
s of its 2.5 s here. The few reference cycles a load may leave are collected once the collector runs
again (it is never turned off for the rest of the process).
"""

from __future__ import annotations

import gc
from contextlib import contextmanager


@contextmanager
def paused():
    """No automatic collection inside the block (nested blocks leave it to the outermost)."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()

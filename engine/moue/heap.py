"""Keep freed memory in the process (glibc): the CLI's and batch workers' setting (issue #20 item 4).

numpy's temporaries of an hour of animation are arrays of 0.1-30 MB. glibc serves blocks above its mmap
threshold (128 KB at start, raised as blocks are freed) with fresh pages and gives them back when they are
freed, and gives back the top of the heap beyond its trim threshold: the next array of that size faults
its pages in again. On this machine a faulted page costs ten times a rewritten one (bench/pipeline.py:
touching 100 MB of new memory takes 180 ms, rewriting it 17 ms). With the thresholds fixed high, freed
blocks stay in the heap and are reused: the 1-hour pipeline runs 20-25 % faster at the same peak RSS.

The process is moue's own (the `moue` command, a batch worker): a library call leaves the embedding
program's allocator alone unless it calls this.
"""

from __future__ import annotations

import ctypes
import os

M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3        # mallopt parameters (glibc's malloc.h)
MMAP_THRESHOLD = 32 * 2**20         # blocks up to 32 MB from the heap (an hour's FAP table is 25 MB); glibc's own
                                    # threshold also grows to 32 MB, but only after a first block is freed
TRIM_THRESHOLD = 256 * 2**20

_done = False


def keep_freed_memory() -> bool:
    """Fix glibc's mmap and trim thresholds high (once); False where the C library is not glibc."""
    global _done
    if _done:
        return True
    try:
        if not os.confstr("CS_GNU_LIBC_VERSION").startswith("glibc"):     # musl, macOS, Windows: no
            return False
        libc = ctypes.CDLL("libc.so.6")
        ok = libc.mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD) == 1 and libc.mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD) == 1
    except (OSError, ValueError, AttributeError):
        return False
    _done = ok
    return ok

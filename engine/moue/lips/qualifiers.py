"""Pass `qualifiers` (paper §7.1): tension degree and articulation degree.

Tension scales muscular strain: lip compression (negative ULH/LLH, as in a bilabial closure) and lip
stretching (positive LW). Articulation scales every target's distance from the rest position (hypo:
targets may not reach their apex). Degrees come from rules/qualifiers.yaml, per segment.
"""

from __future__ import annotations

import numpy as np

from moue.kb.model.names import PARAMS
from moue.lips.state import LipState, writable_targets

ULH, LLH, LW = PARAMS.index("ULH"), PARAMS.index("LLH"), PARAMS.index("LW")
NP = len(PARAMS)
BLOCK = 2048                     # segments scaled at a time (2048 x 2 x NP x 4 floats: 900 kB)


def tension_articulation_v1(st: LipState, params: dict) -> LipState:
    q = st.lang.kb.qualifiers
    tnames, anames = list(q.tension), list(q.articulation)
    if st.qualifier_factors is not None:          # weighed by each emotion's coefficient x intensity
        comp, stretch, amp = (np.ascontiguousarray(st.qualifier_factors[:, k]) for k in range(3))
    else:
        comp = np.array([q.tension[t].compression for t in tnames])[st.tension]     # (n,)
        stretch = np.array([q.tension[t].stretching for t in tnames])[st.tension]
        amp = np.array([q.articulation[a].amplitude for a in anames])[st.articulation]
    if (comp == 1).all() and (stretch == 1).all() and (amp == 1).all():
        return st
    # the targets (n, 2, NP, 4) are scaled BLOCK segments at a time, so that the nine strided
    # operations below read the block from cache, not the whole array from memory nine times; flat
    # views with the factors repeated to match make each operation one long loop
    amp_all = None if (amp == 1).all() else np.repeat(amp, 2 * NP)
    comp2, stretch2 = np.repeat(comp, 2), np.repeat(stretch, 2)
    targets = writable_targets(st)
    for a in range(0, st.n, BLOCK):
        b = min(a + BLOCK, st.n)
        block = targets[a:b]
        flat = block.reshape(-1, 4)                      # columns: apex, middle, time, offset-side value
        sides = block.reshape(-1, NP, 4)
        ca, sa = comp2[2 * a:2 * b], stretch2[2 * a:2 * b]
        for k in (0, 1, 3):                              # not the time
            if amp_all is not None:
                x = flat[:, k]
                np.multiply(x, amp_all[2 * NP * a:2 * NP * b], out=x)
            for p in (ULH, LLH):
                x = sides[:, p, k]
                np.multiply(x, ca, out=x, where=x < 0)
            x = sides[:, LW, k]
            np.multiply(x, sa, out=x, where=x > 0)
    if st.trace is not None:
        st.trace.event("qualifiers", "tension/articulation", st.lang.kb.origin("rules/qualifiers.yaml", ("tension",)),
                       np.arange(st.n), "all",
                       {"compression": comp, "stretching": stretch, "amplitude": amp})
    return st

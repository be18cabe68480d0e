"""Pass `qualifiers` (paper §7.1): tension degree and articulation degree.

Tension scales muscular strain: lip compression (negative ULH/LLH, as in a bilabial closure) and lip
stretching (positive LW). Articulation scales every target's distance from the rest position (hypo:
targets may not reach their apex). Degrees come from rules/qualifiers.yaml, per segment.
"""

from __future__ import annotations

import numpy as np

from moue.kb.names import PARAMS
from moue.lips.state import LipState

ULH, LLH, LW = PARAMS.index("ULH"), PARAMS.index("LLH"), PARAMS.index("LW")


def tension_articulation_v1(st: LipState, params: dict) -> LipState:
    q = st.lang.kb.qualifiers
    tnames, anames = list(q.tension), list(q.articulation)
    comp = np.array([q.tension[t].compression for t in tnames])[st.tension]     # (n,)
    stretch = np.array([q.tension[t].stretching for t in tnames])[st.tension]
    amp = np.array([q.articulation[a].amplitude for a in anames])[st.articulation]
    if (comp == 1).all() and (stretch == 1).all() and (amp == 1).all():
        return st
    t = st.targets
    for k in (0, 1, 3):                                  # apex, middle, offset-side value (not the time)
        if not (amp == 1).all():
            t[..., k] *= amp[:, None, None]
        for p in (ULH, LLH):                             # in place, on views of the targets
            x = t[:, :, p, k]
            np.multiply(x, comp[:, None], out=x, where=x < 0)
        x = t[:, :, LW, k]
        np.multiply(x, stretch[:, None], out=x, where=x > 0)
    if st.trace is not None:
        st.trace.event("qualifiers", "tension/articulation", st.lang.kb.origin("rules/qualifiers.yaml", ("tension",)),
                       np.arange(st.n), "all",
                       {"compression": comp, "stretching": stretch, "amplitude": amp})
    return st

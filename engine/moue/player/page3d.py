"""The 3-D face of `moue view --3d` (issue 35): what the page's three.js scene needs. moue's head (the GLB of
`moue avatar`), and per frame the ARKit weights moue's mapping gives the FAPs (expressions/targets/
arkit.yaml, as the avatar exports write them) and the head and eye rotations (FAPs 48-50, 23-26, in
radians), as a gzip of int16 arrays. The eyeLook* blendshapes are left out: the page turns the eye
nodes instead (the same FAPs; both at once would turn the eyes twice)."""

from __future__ import annotations

import base64

import numpy as np

from moue.targets.names import ARKIT

WEIGHT_SCALE = 10000.0      # a weight 0..1 as int16 0..10000
ANGLE_SCALE = 10000.0       # radians as int16 (+-3.27 rad)
LOOK_AT = (0.0, -0.022, 0.0)    # metres: the middle of the face (eyes at 0, the mouth 73 mm below)


def shown_targets() -> list[str]:
    return [n for n in ARKIT if not n.startswith("eyeLook")]


def scene_data(kb, values: np.ndarray, fps: float):
    """(data3d, glb_b64, frames_b64): the JSON block, the head's GLB and the frames, as base64 text."""
    from moue import __version__
    from moue.avatar import build
    from moue.player.page import _base64, _gzip
    from moue.targets.compute import Sources, arkit_weights, rotations
    v = np.rint(np.nan_to_num(np.asarray(values, dtype=float)))
    if v.ndim == 1:
        v = v[None, :]
    src = Sources(kb, v)
    names = shown_targets()
    keep = [ARKIT.index(n) for n in names]
    w = np.rint(np.clip(arkit_weights(kb, src)[:, keep], 0, 1) * WEIGHT_SCALE).astype("<i2")
    r = np.rint(np.clip(rotations(src), -3.2, 3.2) * ANGLE_SCALE).astype("<i2")
    frames = _base64(_gzip([np.ascontiguousarray(w).tobytes(), np.ascontiguousarray(r).tobytes()]))
    glb = base64.b64encode(build(kb, __version__)).decode("ascii")
    data = {"names": names, "frames": int(len(v)), "fps": fps, "weight_scale": WEIGHT_SCALE,
            "angle_scale": ANGLE_SCALE, "look_at": list(LOOK_AT)}
    return data, glb, frames

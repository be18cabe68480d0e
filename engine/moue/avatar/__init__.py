"""`moue avatar`: a free 3-D head as a glTF 2.0 binary (issue 35; docs/avatars.md "The 3-D head").

moue's MPEG-4 neutral face (moue.player.geometry) with depth (moue.avatar.head), moved by FAPs
(moue.avatar.deform); its morph targets are the ARKit 52 blendshapes and the 15 Oculus visemes, each the
face at the FAP pose that moue's own mappings give that target (moue.avatar.targets). The eyes are nodes
of their own (they turn by FAPs 23-26), under the head node (it turns by FAPs 48-50 about the neck).
"""

from __future__ import annotations

import numpy as np

from moue.avatar import deform, gltf, head
from moue.avatar.targets import TARGETS, morph_poses
from moue.player import geometry as g

MM = 0.001                          # the mesh is built in millimetres; glTF's unit is the metre
LICENCE = "CC0-1.0"
EYE_TURN = 0.3                      # rad: the eyeLook* blendshapes at 1 (expressions/targets/arkit.yaml gains)


def _eye_mesh():
    """A UV sphere of the eyeball's radius, its pole forward (+z): sclera, iris (the 2-D face's
    diameter) and pupil as vertex colours, with a ring at each edge so they stay sharp."""
    r = head.EYE_R
    iris = np.degrees(np.arcsin(g.IRISD0 / 2 / r))
    pupil = np.degrees(np.arcsin(g.PUPIL0 / 2 / r))
    rings = sorted({3.0, pupil - 0.4, pupil + 0.4, (pupil + iris) / 2, iris - 0.5, iris + 0.5, iris + 6,
                    *np.arange(45.0, 180.0, 15.0)})
    n = 24
    pos, col = [(0.0, 0.0, r)], [(0.02, 0.02, 0.02)]
    for a in rings:
        t = np.radians(a)
        c = (0.02, 0.02, 0.02) if a < pupil else (0.30, 0.42, 0.24) if a < iris else (0.96, 0.95, 0.92)
        for j in range(n):
            p = 2 * np.pi * j / n
            pos.append((r * np.sin(t) * np.cos(p), r * np.sin(t) * np.sin(p), r * np.cos(t)))
            col.append(c)
    pos.append((0.0, 0.0, -r))
    col.append((0.96, 0.95, 0.92))
    tris = []
    for j in range(n):
        tris.append((0, 1 + j, 1 + (j + 1) % n))
    for i in range(len(rings) - 1):
        a0, b0 = 1 + i * n, 1 + (i + 1) * n
        for j in range(n):
            jn = (j + 1) % n
            tris += [(a0 + j, b0 + j, a0 + jn), (a0 + jn, b0 + j, b0 + jn)]
    last = 1 + (len(rings) - 1) * n
    for j in range(n):
        tris.append((last + j, len(pos) - 1, last + (j + 1) % n))
    return np.array(pos), np.array(tris), np.array(col)


def _turn(pos: np.ndarray, yaw: float, pitch: float) -> np.ndarray:
    """Points of an eyeball turned about its centre: yaw + to the face's left, pitch + down (MPEG-4)."""
    x, y, z = pos.T
    y, z = y * np.cos(pitch) - z * np.sin(pitch), y * np.sin(pitch) + z * np.cos(pitch)
    x, z = x * np.cos(yaw) + z * np.sin(yaw), -x * np.sin(yaw) + z * np.cos(yaw)
    return np.stack([x, y, z], axis=1)


LOOKS = {"eyeLookOut": (1, 0), "eyeLookIn": (-1, 0), "eyeLookUp": (0, -1), "eyeLookDown": (0, 1)}


def build(kb, version: str = "", skeleton: bool = False) -> bytes:
    """The GLB of moue's head, with the ARKit and Oculus viseme morph targets of this KB's mappings; with
    ``skeleton``, on the nodes of a standing body's skeleton (moue.avatar.rig)."""
    names = list(TARGETS)
    on, off = morph_poses(kb)
    neutral = deform.pose(np.zeros(68))
    posed = deform.pose(on)
    base = deform.pose(off)
    pivot = np.array(g.PIVOT)
    b = gltf.Builder()
    skin_m = b.material("skin", (1.0, 1.0, 1.0), 0.55)
    teeth_m = b.material("teeth", (0.93, 0.91, 0.85), 0.3)
    tongue_m = b.material("tongue", (0.70, 0.30, 0.33), 0.5)
    mouth_m = b.material("mouth", (0.16, 0.04, 0.05), 0.9, double=True)
    eye_m = b.material("eye", (1.0, 1.0, 1.0), 0.15)
    socket_m = b.material("socket", (0.78, 0.52, 0.50), 0.6, double=True)
    sk = head.skin()
    parts = deform.inside_parts()

    def moves(part: str, tris, material, colours=None):
        rest = getattr(neutral, part)[0]
        d = getattr(posed, part) - getattr(base, part)
        return gltf.Primitive((rest - pivot) * MM, tris, material, colours, [d[i] * MM for i in range(len(names))])

    prims = [moves("skin", sk.tris, skin_m, sk.colour),
             moves("teeth_upper", parts["teeth_upper"][1], teeth_m),
             moves("teeth_lower", parts["teeth_lower"][1], teeth_m),
             moves("tongue", parts["tongue"][1], tongue_m),
             moves("mouth", parts["mouth"][1], mouth_m),
             moves("socket_left", parts["socket_left"][1], socket_m),
             moves("socket_right", parts["socket_right"][1], socket_m)]
    head_mesh = b.mesh("Head", prims, names)
    eye_pos, eye_tris, eye_col = _eye_mesh()
    eyes = []
    # the eye nodes are named as skeletons name the eye bones (LeftEye, RightEye): players turn them
    for side, label in ((0, "Left"), (1, "Right")):
        ts = []
        for n in names:
            hit = next(((k, v) for k, v in LOOKS.items() if n == k + label), None)
            if hit is None:
                ts.append(None)
                continue
            (yaw_s, pitch_s) = hit[1]
            # out = towards the eye's own side: the face's left (+x) for the left eye
            yaw = EYE_TURN * yaw_s * (1 if side == 0 else -1)
            ts.append((_turn(eye_pos, yaw, EYE_TURN * pitch_s) - eye_pos) * MM)
        mesh = b.mesh(f"{label}EyeMesh", [gltf.Primitive(eye_pos * MM, eye_tris, eye_m, eye_col, ts)], names)
        eyes.append(b.node({"name": f"{label}Eye", "mesh": mesh,
                            "translation": [float(x) for x in (head.EYE_C[side] - pivot) * MM]}))
    head_fields = {"name": "Head", "mesh": head_mesh, "children": eyes}
    if skeleton:
        root = _skeleton_nodes(b, head_fields)
    else:
        b.node({**head_fields, "translation": [float(x) for x in pivot * MM]})
        root = b.node({"name": "moue_head", "children": [len(b.doc["nodes"]) - 1]})
    asset = {"version": "2.0", "generator": f"moue {version}".strip(),
             "copyright": f"moue's generated head: {LICENCE} (https://creativecommons.org/publicdomain/zero/1.0/)",
             "extras": {"license": LICENCE, "units": "metres; origin at the neck pivot of FAPs 48-50",
                        "targets": "ARKit 52 blendshapes and the 15 Oculus visemes (viseme_*), by moue's FAP mappings"}}
    return b.glb(asset, [root])


def _skeleton_nodes(b, head_fields: dict) -> int:
    """The skeleton's nodes under `Armature` (its root, returned), `Head` carrying the head mesh and eyes."""
    from moue.avatar.rig import skeleton
    bones = skeleton()
    children: dict[str, list[str]] = {}
    for bone, parent, _ in bones:
        children.setdefault(parent, []).append(bone)
    placed = {bone: t for bone, _, t in bones}
    ids: dict[str, int] = {}

    def add(name: str) -> int:
        kids = [add(c) for c in children.get(name, [])]
        node = dict(head_fields) if name == "Head" else {"name": name}
        if name in placed:
            node["translation"] = [float(x) for x in placed[name]]
        if kids:
            node["children"] = node.get("children", []) + kids
        ids[name] = b.node(node)
        return ids[name]
    return add("Armature")

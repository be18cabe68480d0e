"""The consumers of moue's exports, for real (issue 31): TalkingHead (npm `@met4citizen/talkinghead` with npm
`three`, from the registry; .ci/run installs them into $MOUE_TALKINGHEAD_DIR) played in headless Chromium,
and a test avatar it can load.

The avatar is made here: a glTF 2.0 binary with the bones TalkingHead looks up by name (the Mixamo /
Ready Player Me skeleton names its poses use) and one small mesh under the head with the ARKit 52 and
Oculus 15 morph targets, each moving the mesh's vertices a little. Nothing of TalkingHead is copied: the
bone names are the skeleton's standard names, read off its poses."""

from __future__ import annotations

import json
import os
import struct
from pathlib import Path

PINNED = {"@met4citizen/talkinghead": "1.7.0", "three": "0.187.0"}

FINGERS = ["Thumb", "Index", "Middle", "Ring", "Pinky"]


def talkinghead_dir() -> Path | None:
    """The folder holding node_modules/@met4citizen/talkinghead and node_modules/three, or None."""
    d = os.environ.get("MOUE_TALKINGHEAD_DIR")
    if not d:
        return None
    p = Path(d)
    ok = (p / "node_modules/@met4citizen/talkinghead/modules/talkinghead.mjs").is_file() and \
        (p / "node_modules/three/build/three.module.js").is_file()
    return p if ok else None


def _skeleton() -> list[tuple[str, str | None, tuple[float, float, float]]]:
    """(bone, parent, translation in m): a standing adult, Mixamo names."""
    bones = [("Hips", "Armature", (0, 1.0, 0)), ("Spine", "Hips", (0, 0.1, 0)), ("Spine1", "Spine", (0, 0.12, 0)),
             ("Spine2", "Spine1", (0, 0.12, 0)), ("Neck", "Spine2", (0, 0.15, 0)), ("Head", "Neck", (0, 0.1, 0)),
             ("LeftEye", "Head", (0.032, 0.07, 0.09)), ("RightEye", "Head", (-0.032, 0.07, 0.09))]
    for side, s in (("Left", 1), ("Right", -1)):
        bones += [(f"{side}Shoulder", "Spine2", (s * 0.05, 0.12, 0)), (f"{side}Arm", f"{side}Shoulder", (s * 0.1, 0, 0)),
                  (f"{side}ForeArm", f"{side}Arm", (s * 0.27, 0, 0)), (f"{side}Hand", f"{side}ForeArm", (s * 0.25, 0, 0))]
        for k, f in enumerate(FINGERS):
            parent = f"{side}Hand"
            for j in (1, 2, 3):
                name = f"{side}Hand{f}{j}"
                bones.append((name, parent, (s * (0.04 if j == 1 else 0.025), 0, 0.02 * (k - 2) if j == 1 else 0)))
                parent = name
        bones += [(f"{side}UpLeg", "Hips", (s * 0.09, -0.05, 0)), (f"{side}Leg", f"{side}UpLeg", (0, -0.42, 0)),
                  (f"{side}Foot", f"{side}Leg", (0, -0.42, 0)), (f"{side}ToeBase", f"{side}Foot", (0, -0.05, 0.12))]
    return bones


def avatar_glb(path: Path, morphs: list[str]) -> None:
    """Write the test avatar: the skeleton as nodes under `Armature`, and under `Head` a mesh of four
    triangles with one morph target per name of ``morphs`` (mesh.extras.targetNames, as three.js reads it)."""
    verts = [(-0.08, 0.0, 0.1), (0.08, 0.0, 0.1), (0.0, 0.16, 0.1), (0.0, 0.08, 0.16)]
    idx = [0, 1, 3, 1, 2, 3, 2, 0, 3, 0, 2, 1]
    pos = b"".join(struct.pack("<3f", *v) for v in verts)
    ind = struct.pack(f"<{len(idx)}H", *idx) + b"\0\0" * (len(idx) % 2)
    disp = b"".join(struct.pack("<3f", 0.0, -0.01 * (k % 2), 0.005) for k in range(len(verts)))
    buf = pos + ind + disp
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
             {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx) * 2, "target": 34963},
             {"buffer": 0, "byteOffset": len(pos) + len(ind), "byteLength": len(disp), "target": 34962}]
    accessors = [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                  "min": [min(v[i] for v in verts) for i in range(3)], "max": [max(v[i] for v in verts) for i in range(3)]},
                 {"bufferView": 1, "componentType": 5123, "count": len(idx), "type": "SCALAR"},
                 {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC3",
                  "min": [0.0, -0.01, 0.005], "max": [0.0, 0.0, 0.005]}]
    mesh = {"name": "AvatarHead", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0,
                                                   "targets": [{"POSITION": 2} for _ in morphs]}],
            "weights": [0.0] * len(morphs), "extras": {"targetNames": list(morphs)}}
    bones = _skeleton()
    names = ["Armature"] + [b for b, _, _ in bones] + ["AvatarHeadMesh"]
    index = {n: i for i, n in enumerate(names)}
    nodes = [{"name": "Armature", "children": []}]
    for b, _, t in bones:
        nodes.append({"name": b, "translation": list(map(float, t)), "children": []})
    nodes.append({"name": "AvatarHeadMesh", "mesh": 0})
    for b, parent, _ in bones:
        nodes[index[parent]]["children"].append(index[b])
    nodes[index["Head"]]["children"].append(index["AvatarHeadMesh"])
    for n in nodes:
        if "children" in n and not n["children"]:
            del n["children"]
    gltf = {"asset": {"version": "2.0", "generator": "moue tests"}, "scene": 0, "scenes": [{"nodes": [0]}],
            "nodes": nodes, "meshes": [mesh], "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.7, 0.6, 1]}}],
            "buffers": [{"byteLength": len(buf)}], "bufferViews": views, "accessors": accessors}
    js = json.dumps(gltf, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    buf += b"\0" * (-len(buf) % 4)
    body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(buf), b"BIN\0") + buf
    path.write_bytes(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)


PAGE = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>moue in TalkingHead</title></head><body>
<div id="avatar" style="width:400px;height:400px"></div>
<script type="importmap">{ "imports": {
  "talkinghead": "./node_modules/@met4citizen/talkinghead/modules/talkinghead.mjs",
  "three": "./node_modules/three/build/three.module.js",
  "three/addons/": "./node_modules/three/examples/jsm/" } }</script>
<script type="module">
import { TalkingHead } from "talkinghead";
const M = window.__th = { ready: false, samples: [], error: null };
try {
  const head = new TalkingHead(document.getElementById("avatar"), { lipsyncModules: [], cameraView: "head",
                                                                   avatarMood: "neutral" });
  await head.showAvatar({ url: "./avatar.glb", body: "F", avatarMood: "neutral" });
  let mesh = null;
  head.armature.traverse((x) => { if (x.morphTargetDictionary && !mesh) mesh = x; });
  M.names = Object.keys(mesh.morphTargetDictionary);
  M.play = async (names) => {
    const data = await (await fetch("speak.json")).json();
    const ms = data.anim.dt.reduce((a, b) => a + b, 0) + 200;
    const audio = head.audioCtx.createBuffer(1, Math.ceil(ms / 1000 * 22050), 22050);
    await head.audioCtx.resume();
    head.speakAudio({ audio, ...data });
    const t0 = performance.now();
    let start = null;                    // the animation clock at moue's first value (the audio starts then)
    return await new Promise((done) => {
      const step = () => {
        if (start === null) {         // moue's track enters the queue when the audio starts, on its clock
          const item = head.animQueue.find((x) => x.template && x.template.name === "moue");
          if (item) start = item.ts[0];
        }
        if (start !== null) {
          M.samples.push([head.animClock - start, ...names.map((n) => mesh.morphTargetInfluences[mesh.morphTargetDictionary[n]])]);
        }
        if (performance.now() - t0 < ms + 1500) requestAnimationFrame(step); else done(M.samples.length);
      };
      requestAnimationFrame(step);
    });
  };
  M.ready = true;
} catch (e) { M.error = String(e && e.stack || e); }
</script></body></html>
"""

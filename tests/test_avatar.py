"""`moue avatar` (issue 35): moue's own 3-D head as a glTF binary, checked as its users receive it: the file
(names, size, licence, bytes), the geometry its morph targets move (the same points moue's FAPs move),
and the head inside real consumers: Khronos' glTF validator (npm), three.js in headless Chromium, Blender
(PyPI bpy 4.2). TalkingHead plays it in tests/test_consumers.py."""

from __future__ import annotations

import dataclasses
import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

import consumers
from moue.avatar import deform, gltf, head
from moue.avatar.targets import TARGETS, VISEME_TARGETS, morph_poses
from moue.targets.names import ARKIT

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture(scope="module")
def glb(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("avatar") / "head.glb"
    p = subprocess.run([sys.executable, "-m", "moue", "avatar", "-o", str(out)], capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    assert p.stderr.startswith(f"moue avatar: {out}: 0.") and "52 ARKit and 15 viseme morph targets" in p.stderr
    return out


def test_the_head_is_a_deterministic_cc0_glb_under_2_mb_with_the_52_arkit_and_15_viseme_targets(glb, tmp_path):
    data = glb.read_bytes()
    assert len(data) <= 2_000_000
    again = tmp_path / "again.glb"
    p = subprocess.run([sys.executable, "-m", "moue", "avatar", "-o", str(again), "-q"], capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0 and p.stderr == ""
    assert again.read_bytes() == data                                    # deterministic bytes
    doc, _ = gltf.read_glb(data)
    assert doc["asset"]["version"] == "2.0" and doc["asset"]["extras"]["license"] == "CC0-1.0"
    assert "CC0" in doc["asset"]["copyright"]
    names = [f"viseme_{v}" for v in ("sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "I", "O", "U")]
    assert len(ARKIT) == 52 and list(TARGETS) == list(ARKIT) + names
    for mesh in doc["meshes"]:                 # the head and both eyes: every target, by its convention's name
        assert mesh["extras"]["targetNames"] == list(TARGETS)
        assert all(len(p["targets"]) == 67 for p in mesh["primitives"])
    nodes = {n["name"]: n for n in doc["nodes"]}
    assert {"Head", "LeftEye", "RightEye"} <= set(nodes)
    assert [doc["nodes"][c]["name"] for c in nodes["Head"]["children"]] == ["LeftEye", "RightEye"]


def test_a_wrong_output_name_is_refused_and_nothing_written(tmp_path):
    out = tmp_path / "head.gltf"
    p = subprocess.run([sys.executable, "-m", "moue", "avatar", "-o", str(out)], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 2 and not out.exists()
    assert p.stderr == f"{out}: IN010 the avatar is written as a glTF binary: name the output .glb\n"


@pytest.fixture(scope="module")
def posed(kb):
    """Neutral skin and the skin of neutral + each target's displacement (mm), as the GLB stores them."""
    on, off = morph_poses(kb)
    neutral, a, b = deform.pose(np.zeros(68)), deform.pose(on), deform.pose(off)
    moved = deform.Pose(*[getattr(neutral, f.name)[0] + getattr(a, f.name) - getattr(b, f.name)
                          for f in dataclasses.fields(deform.Pose)])
    return neutral, moved, {n: i for i, n in enumerate(TARGETS)}


def _mid_opening(skin: np.ndarray) -> np.ndarray:
    """Inner lip opening at the middle (mm) of (F, V, 3) skins: upper inner lip minus lower inner lip."""
    sk = head.skin()
    (iu, ku, fu), (il, kl, fl) = sk.lip["ul"], sk.lip["ll"]
    u = iu[(ku == 7) & (fu == 0)][0]
    lo = il[(kl == 7) & (fl == 0)][0]
    return skin[:, u, 1] - skin[:, lo, 1]


def test_the_targets_open_and_close_the_mouth_and_eyes_as_their_names_say(posed):
    neutral, p, at = posed
    opening = _mid_opening(p.skin)
    assert abs(_mid_opening(neutral.skin)[0]) < 1e-9                     # the neutral lips touch
    assert opening[at["viseme_aa"]] > 8.0                                # /a/ open ...
    assert opening[at["viseme_PP"]] == 0.0                               # ... /p b m/ closed (pressed: they meet)
    assert opening[at["viseme_aa"]] > opening[at["viseme_E"]] > opening[at["viseme_I"]] > 0
    assert opening[at["jawOpen"]] > 5.0                                  # ARKit's jawOpen takes the lower lip
    x, y, z = neutral.skin[0].T
    front = np.flatnonzero((np.abs(x) < 3) & (z > 0))
    chin = front[np.argmin(y[front])]                                    # the chin's lowest point
    drop = neutral.skin[0, chin, 1] - p.skin[at["jawOpen"], chin, 1]
    assert 6.0 < drop < 8.5                                              # JAW 25 mm x gain 11 = 275 MNS = 7.5 mm
    assert p.teeth_lower[at["jawOpen"], :, 1].max() < neutral.teeth_lower[0, :, 1].max() - 6
    # jawOpen + mouthClose: the jaw down, the lips together (ARKit's pair)
    both = neutral.skin + (p.skin[at["jawOpen"]] - neutral.skin[0]) + (p.skin[at["mouthClose"]] - neutral.skin[0])
    assert abs(_mid_opening(both)[0]) < 0.3
    # a blink closes its own eye only: the upper lid's margin on the lower one
    sk = head.skin()
    for name, e in (("eyeBlinkLeft", 0), ("eyeBlinkRight", 1)):
        up, lo = sk.lid[(e, "up")][0], sk.lid[(e, "lo")][0]
        other_up, other_lo = sk.lid[(1 - e, "up")][0], sk.lid[(1 - e, "lo")][0]
        gap = p.skin[at[name], up, 1] - p.skin[at[name], lo, 1]
        assert gap.max() < 0.05 and gap.min() >= 0
        assert (p.skin[at[name], other_up, 1] - p.skin[at[name], other_lo, 1]).max() > 9.0
    # no target crosses the lips: the upper inner contour never below the lower one (but mouthClose, which
    # is made to be shown over jawOpen, as ARKit's is: alone it lifts the lower lip through the upper)
    iu, ku, fu = sk.lip["ul"]
    il, kl, fl = sk.lip["ll"]
    up = iu[fu == 0][np.argsort(ku[fu == 0])]
    lo = il[fl == 0][np.argsort(kl[fl == 0])]
    gap = p.skin[:, up, 1] - p.skin[:, lo, 1]
    crossing = {TARGETS[i] for i in np.flatnonzero((gap < -1e-9).any(axis=1))}
    assert crossing == {"mouthClose"}
    assert set(VISEME_TARGETS.values()) <= set(at)


def test_arkit_weights_of_an_animation_move_the_head_as_its_faps_do(kb, posed):
    """What a consumer shows (moue's ARKit weights on this head's targets) against the head moved by the FAPs
    themselves, on every frame of the paper's example: the lips open alike (mm)."""
    import moue
    from moue.targets.compute import Sources, arkit_weights
    neutral, p, at = posed
    table = moue.animate(EXAMPLES / "anger.apml", kb=kb).result.table
    src = Sources(kb, table=table)
    weights = arkit_weights(kb, src)
    values = np.zeros((src.n_frames, 68))
    values[:, [n - 1 for n in table.used]] = np.rint(table.rows.T)
    truth = deform.pose(values).skin
    idx = [at[n] for n in ARKIT]
    blend = neutral.skin[0] + np.einsum("fc,cvk->fvk", weights, p.skin[idx] - neutral.skin[0])
    want, got = _mid_opening(truth), _mid_opening(blend)
    assert want.max() > 10                                               # the example opens the mouth
    assert np.abs(got - want).mean() < 0.4 and np.abs(got - want).max() < 1.5
    sk = head.skin()
    lips = np.concatenate([sk.lip["ul"][0], sk.lip["ll"][0]])
    err = np.linalg.norm(blend[:, lips] - truth[:, lips], axis=2)
    assert np.percentile(err, 95) < 2.0


# -- in real consumers ----------------------------------------------------------------------------------------

def test_khronos_gltf_validator_finds_no_error_or_warning(glb, tmp_path):
    d = os.environ.get("MOUE_GLTF_VALIDATOR_DIR")
    node = shutil.which("node")
    if not d or not (Path(d) / "node_modules/gltf-validator").is_dir() or not node:
        pytest.skip("needs $MOUE_GLTF_VALIDATOR_DIR (npm gltf-validator) and node: .ci/run installs them")
    script = tmp_path / "validate.mjs"
    script.write_text(VALIDATE)
    reports = []
    for args in ([], ["--skeleton"]):
        out = tmp_path / f"head{len(args)}.glb"
        if args:
            p = subprocess.run([sys.executable, "-m", "moue", "avatar", *args, "-o", str(out), "-q"],
                               capture_output=True, text=True, timeout=300)
            assert p.returncode == 0, p.stderr
        else:
            out = glb
        p = subprocess.run([node, str(script), str(out)], capture_output=True, text=True, timeout=120,
                           env={**os.environ, "GLTF_DIR": str(Path(d) / "node_modules")})
        assert p.returncode == 0, p.stderr
        reports.append(json.loads(p.stdout))
    for r in reports:
        issues = r["issues"]
        assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]
        assert r["info"]["hasMorphTargets"] and r["info"]["animationCount"] == 0
    plain = reports[0]
    assert plain["issues"]["numInfos"] == 0 and plain["issues"]["numHints"] == 0
    print(f"glTF validator: {plain['info']['totalVertexCount']} vertices, {plain['info']['totalTriangleCount']} "
          f"triangles, {plain['info']['drawCallCount']} draw calls, no issue")


VALIDATE = """
import fs from "fs";
import { createRequire } from "module";
const require = createRequire(process.env.GLTF_DIR + "/");
const validator = require("gltf-validator");
const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(process.argv[2])), { maxIssues: 100 });
console.log(JSON.stringify({ issues: report.issues, info: report.info }));
"""


THREE_PAGE = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body style="margin:0">
<script type="importmap">{ "imports": { "three": "./node_modules/three/build/three.module.js",
  "three/addons/": "./node_modules/three/examples/jsm/" } }</script>
<script type="module">
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
const M = window.__moue = { ready: false, error: null };
try {
  const W = 400, H = 400;
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setSize(W, H);
  document.body.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x8899aa);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.5));
  const light = new THREE.DirectionalLight(0xffffff, 2.0); light.position.set(0, 0.4, 1); scene.add(light);
  const gltf = await new GLTFLoader().loadAsync("./head.glb");
  scene.add(gltf.scene);
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isMesh && o.morphTargetDictionary) meshes.push(o); });
  M.meshes = meshes.map((m) => [m.parent.name || m.name, Object.keys(m.morphTargetDictionary).length]);
  M.names = Object.keys(meshes[0].morphTargetDictionary);
  const camera = new THREE.PerspectiveCamera(20, 1, 0.01, 10);
  camera.position.set(0, -0.02, 0.75); camera.lookAt(0, -0.02, 0);
  scene.updateMatrixWorld(true);
  const at = (x, y, z) => { const v = new THREE.Vector3(x, y, z).project(camera);
                             return [(v.x + 1) / 2 * W, (1 - v.y) / 2 * H]; };
  const canvas = document.createElement("canvas"); canvas.width = W; canvas.height = H;
  const ctx = canvas.getContext("2d");
  M.shot = (weights, boxes) => {
    for (const m of meshes) { m.morphTargetInfluences.fill(0);
      for (const k in weights) { const i = m.morphTargetDictionary[k]; if (i !== undefined) m.morphTargetInfluences[i] = weights[k]; } }
    renderer.render(scene, camera);
    ctx.drawImage(renderer.domElement, 0, 0);
    const out = {};
    for (const [name, [x, y, z, r]] of Object.entries(boxes)) {
      const [cx, cy] = at(x, y, z);
      const d = ctx.getImageData(Math.round(cx - r), Math.round(cy - r), 2 * r, 2 * r).data;
      let inside = 0, white = 0;
      for (let i = 0; i < d.length; i += 4) {
        const l = 0.3 * d[i] + 0.59 * d[i + 1] + 0.11 * d[i + 2];
        const grey = Math.abs(d[i] - d[i + 2]) < 30 && Math.abs(d[i] - d[i + 1]) < 30;
        if (grey && l > 170) white++;                       // sclera, teeth
        if (l < 80 || (grey && l > 170)) inside++;          // what shows through open lips: cavity, teeth
      }
      out[name] = { inside, white, n: d.length / 4 };
    }
    return out;
  };
  M.ready = true;
} catch (e) { M.error = String(e && e.stack || e); M.ready = true; }
</script></body></html>
"""


@pytest.fixture(scope="module")
def three_site(glb, tmp_path_factory):
    th = consumers.talkinghead_dir()
    if th is None or not shutil.which("chromium"):
        pytest.skip("needs npm three ($MOUE_TALKINGHEAD_DIR) and chromium: .ci/run installs both")
    site = tmp_path_factory.mktemp("three")
    (site / "node_modules").symlink_to(th / "node_modules")
    shutil.copy(glb, site / "head.glb")
    (site / "page.html").write_text(THREE_PAGE)

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(site)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    from browser import Browser
    b = Browser(400, 400)
    b.open(f"http://127.0.0.1:{server.server_address[1]}/page.html")
    yield b
    b.close()
    server.shutdown()


def test_three_js_loads_the_head_and_shows_the_mouth_and_eyes_its_targets_say(three_site):
    b = three_site
    assert b.evaluate("window.__moue.error") is None
    assert b.evaluate("window.__moue.names") == list(TARGETS)
    meshes = b.evaluate("window.__moue.meshes")
    assert all(n == 67 for _, n in meshes) and len(meshes) == 9       # 7 head primitives, 2 eyes
    mm = 0.001
    # boxes (world metres, half-size in pixels at 1.5 px/mm): between the teeth at /a/, and the sclera on the
    # outer side of each iris
    mouth = [0.0, (head.g.MOUTH_Y - 4) * mm, 0.035, 5]
    sclera = [[s * 42 * mm, 1.2 * mm, (head.EYE_C[0, 2] + 6.6) * mm, 2] for s in (1, -1)]
    boxes = json.dumps({"mouth": mouth, "left": sclera[0], "right": sclera[1]})

    def shot(weights):
        return b.evaluate(f"window.__moue.shot({json.dumps(weights)}, {boxes})")
    rest, aa, pp, blink = shot({}), shot({"viseme_aa": 1}), shot({"viseme_PP": 1}), shot({"eyeBlinkLeft": 1})
    n, e = rest["mouth"]["n"], rest["left"]["n"]
    print(f"three.js: mouth interior pixels rest {rest['mouth']['inside']}, /a/ {aa['mouth']['inside']}, /p/ "
          f"{pp['mouth']['inside']} of {n}; sclera white left {rest['left']['white']} of {e} -> "
          f"{blink['left']['white']} at a left blink (right {rest['right']['white']} -> {blink['right']['white']})")
    assert aa["mouth"]["inside"] > 0.8 * n and pp["mouth"]["inside"] < 0.15 * n and rest["mouth"]["inside"] == 0
    assert rest["left"]["white"] > 0.6 * e and rest["right"]["white"] > 0.6 * e
    assert blink["left"]["white"] == 0 and blink["right"]["white"] == rest["right"]["white"]
    assert not b.console_errors()


BLENDER_IMPORT_GLB = r'''
import json, sys
import bpy
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=sys.argv[1])
out = {}
for o in bpy.data.objects:
    if o.type != "MESH":
        continue
    keys = o.data.shape_keys.key_blocks if o.data.shape_keys else []
    jaw = keys["jawOpen"] if "jawOpen" in keys else None
    move = max(((a.co - b.co).length for a, b in zip(jaw.data, keys[0].data)), default=0.0) if jaw else 0.0
    out[o.name] = {"keys": [k.name for k in keys], "vertices": len(o.data.vertices), "jaw_move": move,
                   "parent": o.parent.name if o.parent else None}
with open(sys.argv[2], "w") as fh:
    json.dump(out, fh)
import os
os._exit(0)       # bpy as a module can crash in its own teardown after the work is done
'''


def test_blender_imports_the_head_with_every_target_as_a_shape_key(glb, tmp_path):
    py = os.environ.get("MOUE_BPY_PYTHON")
    if not py or not os.path.exists(py):
        pytest.skip("needs $MOUE_BPY_PYTHON (a venv with PyPI bpy 4.2: .ci/run makes it)")
    script = tmp_path / "import_glb.py"
    script.write_text(BLENDER_IMPORT_GLB)
    out = tmp_path / "objects.json"
    p = subprocess.run([py, str(script), str(glb), str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, (p.returncode, p.stdout[-2000:], p.stderr[-2000:])
    objects = json.loads(out.read_text())
    assert {"Head", "LeftEye", "RightEye"} <= set(objects)
    for name in ("Head", "LeftEye", "RightEye"):
        assert objects[name]["keys"] == ["Basis"] + list(TARGETS)
    assert objects["LeftEye"]["parent"] == objects["RightEye"]["parent"] == "Head"
    assert 0.0065 < objects["Head"]["jaw_move"] < 0.0085     # metres: the chin down about 7 mm at jawOpen 1 (the jaw 7.5)
    assert objects["LeftEye"]["jaw_move"] == 0.0

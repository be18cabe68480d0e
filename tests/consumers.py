"""The consumers of moue's exports, for real (issue 31): TalkingHead (npm `@met4citizen/talkinghead` with npm
`three`, from the registry; .ci/run installs them into $MOUE_TALKINGHEAD_DIR) played in headless Chromium,
with moue's own head as its avatar (`moue avatar --skeleton`, issue 35: the head on the Mixamo / Ready
Player Me skeleton nodes TalkingHead looks up by name, with the ARKit 52 and Oculus 15 morph targets)."""

from __future__ import annotations

import os
from pathlib import Path

PINNED = {"@met4citizen/talkinghead": "1.7.0", "three": "0.187.0"}


def talkinghead_dir() -> Path | None:
    """The folder holding node_modules/@met4citizen/talkinghead and node_modules/three, or None."""
    d = os.environ.get("MOUE_TALKINGHEAD_DIR")
    if not d:
        return None
    p = Path(d)
    ok = (p / "node_modules/@met4citizen/talkinghead/modules/talkinghead.mjs").is_file() and \
        (p / "node_modules/three/build/three.module.js").is_file()
    return p if ok else None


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

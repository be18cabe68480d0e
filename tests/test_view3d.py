"""`moue view --3d` (issue 35): moue's head drawn by three.js inside the offline page, checked in a real
headless Chromium (SwiftShader's WebGL) as a person sees it: mouth open at /a/ and closed at /m/, the eyes
closed during a blink, the head turned at a yaw peak; three.js vendored from npm as published."""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import consumers
from moue.player import geometry as g

ROOT = Path(__file__).resolve().parents[1]
VENDOR = ROOT / "engine/moue/player/vendor/three"
HAS_CHROMIUM = bool(shutil.which("chromium"))


def test_three_js_is_npm_s_0_187_0_unchanged_with_its_licence():
    readme = (VENDOR / "README.md").read_text()
    for name in ("three.core.js", "three.module.js"):
        digest = hashlib.sha256((VENDOR / name).read_bytes()).hexdigest()
        assert f"{digest}  {name}" in readme
    assert (VENDOR / "LICENSE").read_text().startswith("The MIT License")
    th = consumers.talkinghead_dir()
    if th is not None:                                  # npm's own copy of the same version (.ci/run)
        npm = th / "node_modules/three"
        assert json.loads((npm / "package.json").read_text())["version"] == "0.187.0"
        for name in ("three.core.js", "three.module.js"):
            assert (npm / "build" / name).read_bytes() == (VENDOR / name).read_bytes()


def test_the_joined_script_defines_three_s_renderer_and_objects(tmp_path):
    node = shutil.which("node")
    if not node:
        pytest.skip("needs node (.ci/run installs it)")
    from moue.player.three import bundle
    script = tmp_path / "three.js"
    script.write_text(bundle() + "\nconsole.log(JSON.stringify([typeof THREE.WebGLRenderer, typeof THREE.Mesh, "
                      "typeof THREE.MeshStandardMaterial, THREE.REVISION]))")
    p = subprocess.run([node, str(script)], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr[-2000:]
    assert json.loads(p.stdout) == ["function", "function", "function", "187"]


def _fap_file(path: Path) -> None:
    """A .fap stream: rest, a blink (both upper lids 1024 IRISD units: on the lower lids), a head turned
    0.3 rad to the face's left (head_yaw 30000 AU), rest; 10 frames each at 25 fps."""
    frames = [{}] * 10 + [{19: 1024, 20: 1024}] * 10 + [{49: 30000}] * 10 + [{}] * 10
    lines = ["2.1 synthetic 25 %d" % len(frames)]
    for f, v in enumerate(frames):
        lines.append(" ".join("1" if n in v else "0" for n in range(1, 69)))
        lines.append(" ".join([str(f)] + [str(v[n]) for n in sorted(v)]))
    path.write_text("\n".join(lines) + "\n")


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    if not HAS_CHROMIUM:
        pytest.skip("needs chromium (.ci/run installs it)")
    d = tmp_path_factory.mktemp("view3d")
    out = {}
    fap = d / "moves.fap"
    _fap_file(fap)
    for name, args in (("anger", [str(ROOT / "examples/anger.apml")]), ("moves", [str(fap)])):
        page = d / f"{name}.html"
        p = subprocess.run([sys.executable, "-m", "moue", "view", *args, "--3d", "-o", str(page)],
                           capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        out[name] = page
    return out


PROBE = """(() => {
  const V = window.moue3d, c = V.canvas, w = c.clientWidth, h = c.clientHeight;
  const k = document.createElement("canvas"); k.width = w; k.height = h;
  const x = k.getContext("2d"); x.drawImage(c, 0, 0, w, h);
  const out = {};
  for (const [name, [px, py, pz, r]] of Object.entries(%s)) {
    const [cx, cy] = V.project(px, py, pz);
    const d = x.getImageData(Math.round(cx - r), Math.round(cy - r), 2 * r, 2 * r).data;
    let inside = 0, white = 0;
    for (let i = 0; i < d.length; i += 4) {
      const l = 0.3 * d[i] + 0.59 * d[i + 1] + 0.11 * d[i + 2];
      const grey = Math.abs(d[i] - d[i + 2]) < 30 && Math.abs(d[i] - d[i + 1]) < 30;
      if (grey && l > 170) white++;
      if (l < 110 || (grey && l > 170)) inside++;          // the cavity's dark red, the teeth
    }
    out[name] = { inside, white, n: d.length / 4, at: [cx, cy] };
  }
  // the irises (the only green of the page): their centre, in canvas pixels
  const all = x.getImageData(0, 0, w, h).data;
  let sx = 0, sn = 0;
  for (let i = 0; i < all.length; i += 4) {
    if (all[i + 1] > all[i] + 8 && all[i + 1] > all[i + 2] + 8) { sx += (i / 4) %% w; sn++; }
  }
  out.iris_x = sx / Math.max(1, sn);
  out.iris_n = sn;
  return out;
})()"""

MM = 0.001
BOXES = json.dumps({
    "mouth": [0.0, (g.MOUTH_Y - 4) * MM, 0.035, 5],
    "left": [42 * MM, 1.2 * MM, 0.0234, 2],
    "right": [-42 * MM, 1.2 * MM, 0.0234, 2],
})


def _probe(b, page: Path, t: float) -> dict:
    b.open(f"file://{page}#t={t:.3f}")
    assert b.evaluate("window.__moue.ready && !!window.moue3d")
    return b.evaluate(PROBE % BOXES)


def test_the_3d_page_shows_the_mouth_eyes_and_head_as_the_faps_move_them(pages):
    import moue
    from browser import Browser
    result = moue.animate(ROOT / "examples/anger.apml").result
    utt = result.utt
    mids = {}
    for ph in utt.phones:                         # the middle of the first /a/ (stressed or not) and /m/
        if ph.base in ("a", "m") and ph.base not in mids:
            mids[ph.base] = round((ph.start + ph.end) / 2 * 25) / 25 + 0.001     # the frame nearest its middle
    b = Browser(1200, 800)
    try:
        a, m = _probe(b, pages["anger"], mids["a"]), _probe(b, pages["anger"], mids["m"])
        info = b.evaluate("[window.moue3d.targets, document.getElementById('facemode').value]")
        assert info == [[67] * 9, "3d"]
        rest = _probe(b, pages["moves"], 0.2)
        blink = _probe(b, pages["moves"], 0.6)
        turned = _probe(b, pages["moves"], 1.0)
        errors = b.console_errors()
        requests = [u for u in b.requests() if not u.startswith(("file:", "data:", "blob:"))]
    finally:
        b.close()
    n = a["mouth"]["n"]
    print(f"3-D page: mouth interior {a['mouth']['inside']}/{n} px at /a/ ({mids['a']:.3f} s), "
          f"{m['mouth']['inside']}/{n} at /m/ ({mids['m']:.3f} s); sclera {rest['left']['white']}, "
          f"{rest['right']['white']} -> {blink['left']['white']}, {blink['right']['white']} at a blink; the "
          f"irises' centre {rest['iris_x']:.1f} -> {turned['iris_x']:.1f} px with the head turned 0.3 rad")
    assert a["mouth"]["inside"] > 0.8 * n and m["mouth"]["inside"] < 0.2 * n       # (the lips meet along a dark line)
    e = rest["left"]["n"]
    assert rest["left"]["white"] > 0.5 * e and rest["right"]["white"] > 0.5 * e
    assert blink["left"]["white"] == 0 and blink["right"]["white"] == 0
    # yaw + = to the face's left, the viewer's right: the eyes move right by about (their depth in front
    # of the neck, 72 mm) x sin(0.3) = 21 mm, ~40 px at this page's scale; closed lids hide the irises
    assert rest["iris_n"] > 100 and blink["iris_n"] == 0
    assert turned["iris_x"] - rest["iris_x"] > 25
    assert errors == [] and requests == []


def test_the_3d_page_keeps_the_strict_csp_and_its_2d_switch(pages):
    text = pages["anger"].read_text()
    csp = text.split('http-equiv="Content-Security-Policy" content="', 1)[1].split('"', 1)[0]
    assert "unsafe-inline" not in csp.split("script-src", 1)[1].split(";", 1)[0]
    assert csp.count("'sha256-") == 3                  # three.js, the 3-D viewer, the page's own script
    assert "https://" not in csp and "http://" not in csp
    assert '<option value="2d">2-D</option>' in text
    plain = pages["anger"].with_name("plain.html")
    p = subprocess.run([sys.executable, "-m", "moue", "view", str(ROOT / "examples/anger.apml"), "-o", str(plain), "-q"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    small = plain.read_text()
    assert "THREE" not in small and len(small) < len(text) - 2_000_000
    assert np.isfinite(len(small))

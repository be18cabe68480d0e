"""moue's exports inside the programs that consume them (issue 31): TalkingHead from the npm registry in
headless Chromium. Each test loads what a user would, and reads back what the consumer did with it."""

from __future__ import annotations

import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import threading

import numpy as np
import pytest

from conftest import EXAMPLES
import consumers

HAS_CHROMIUM = bool(shutil.which("chromium"))


@pytest.fixture(scope="module")
def talkinghead_site(tmp_path_factory):
    th = consumers.talkinghead_dir()
    if th is None or not HAS_CHROMIUM:
        pytest.skip("needs $MOUE_TALKINGHEAD_DIR (npm @met4citizen/talkinghead and three) and chromium: .ci/run "
                    "installs both")
    site = tmp_path_factory.mktemp("th")
    (site / "node_modules").symlink_to(th / "node_modules")
    p = subprocess.run([sys.executable, "-m", "moue", "avatar", "--skeleton", "-o", str(site / "avatar.glb"), "-q"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    (site / "page.html").write_text(consumers.PAGE)
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass
    handler = functools.partial(Quiet, directory=str(site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    from browser import Browser
    b = Browser(600, 600)
    yield site, f"http://127.0.0.1:{server.server_address[1]}/page.html", b
    b.close()
    server.shutdown()


def _open(b, url):
    import time
    b.call("Page.navigate", session=True, url=url)
    deadline = time.time() + 60
    while time.time() < deadline:
        try:
            state = b.evaluate("window.__th && [window.__th.ready, window.__th.error]")
        except RuntimeError:
            state = None
        if state and (state[0] or state[1]):
            assert not state[1], state[1]
            return
        time.sleep(0.1)
    raise TimeoutError("TalkingHead did not load the avatar")


def test_talkinghead_plays_moue_on_time_with_the_mouth_moving_as_moue_says(talkinghead_site, tmp_path):
    site, url, b = talkinghead_site
    out = site / "speak.json"
    p = subprocess.run([sys.executable, "-m", "moue", "animate", str(EXAMPLES / "anger.apml"), "-o", str(out),
                        "--format", "talkinghead", "-q"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    data = json.loads(out.read_text())
    _open(b, url)
    names = ["jawOpen", "browDownLeft", "viseme_aa", "viseme_PP"]
    b.evaluate("new Promise((done) => setTimeout(done, 1500))", timeout=30)     # the first frames drawn
    n = b.evaluate(f"window.__th.play({json.dumps(names)})", timeout=120)
    samples = np.array(b.evaluate("window.__th.samples"), dtype=float)
    gaps = np.diff(np.unique(samples[:, 0]))              # the animation clock at each drawn frame
    print(f"TalkingHead with moue's head: frame interval median {np.median(gaps):.1f} ms, max {gaps.max():.1f} ms")
    assert n > 60 and samples.shape[1] == 1 + len(names)
    t = samples[:, 0]
    fps_ms = 40.0
    moue_t = np.arange(len(data["anim"]["vs"]["jawOpen"])) * fps_ms     # frame k at k x 40 ms (dt[0] = 0)
    inside = (t >= 0) & (t <= moue_t[-1])
    got = samples[inside, 1]

    def rms(lag):
        want = np.interp(t[inside] - lag, moue_t, data["anim"]["vs"]["jawOpen"])
        return float(np.sqrt(np.mean((got - want) ** 2)))
    lags = np.arange(-120, 121, 5)
    errors = [rms(lag) for lag in lags]
    best = int(lags[int(np.argmin(errors))])
    print(f"TalkingHead: best-fit lag {best} ms, RMS {min(errors):.3f} (at 0: {rms(0):.3f}, at 40: {rms(40):.3f})")
    assert abs(best) <= 20 and min(errors) < 0.05          # within half a frame, the values as moue's
    # what a person sees: anger's brows down at its apex, and one track on the mouth (no viseme on top)
    assert samples[inside, 2].max() > 0.9
    assert samples[:, 3].max() < 0.01 and samples[:, 4].max() < 0.01
    # the jaw open at every open vowel's middle as moue's track has it, closed at the bilabials
    for word_start, jaw in zip(moue_t, data["anim"]["vs"]["jawOpen"]):
        k = int(np.argmin(np.abs(t - word_start)))
        if inside[k] and jaw > 0.3 and abs(t[k] - word_start) <= 20:       # a frame drawn at that moment
            assert samples[k, 1] > 0.5 * jaw, (word_start, jaw, samples[k, 1])


# -- Blender (PyPI bpy 4.2, in its own venv: .ci/run makes it and sets $MOUE_BPY_PYTHON) -----------------

BLENDER_IMPORT = r'''
import csv, json, sys
import bpy
src, out = sys.argv[1], sys.argv[2]
rows = list(csv.reader(open(src, newline="")))
head = rows[0]
assert head[:2] == ["Timecode", "BlendShapeCount"], head[:2]
count = int(rows[1][1])
names = head[2:2 + 52]                                 # the ARKit blendshapes (then the rotations)
bpy.ops.wm.read_factory_settings(use_empty=True)
mesh = bpy.data.meshes.new("face")
mesh.from_pydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [], [(0, 1, 2)])
obj = bpy.data.objects.new("face", mesh)
bpy.context.scene.collection.objects.link(obj)
obj.shape_key_add(name="Basis")
for n in names:
    obj.shape_key_add(name=n)
blocks = obj.data.shape_keys.key_blocks
for f, row in enumerate(rows[1:], 1):                   # one CSV row a frame (the Live Link Face recording)
    for n, v in zip(names, row[2:2 + 52]):
        blocks[n].value = float(v)
        blocks[n].keyframe_insert("value", frame=f)
curves = {fc.data_path: fc for fc in obj.data.shape_keys.animation_data.action.fcurves}
json.dump({"count": count, "names": names,
           "values": {n: [curves['key_blocks["%s"].value' % n].evaluate(f) for f in range(1, len(rows))]
                      for n in names}}, open(out, "w"))
'''


def test_blender_keys_the_live_link_csv_exactly(tmp_path):
    py = os.environ.get("MOUE_BPY_PYTHON")
    if not py or not os.path.exists(py):
        pytest.skip("needs $MOUE_BPY_PYTHON (a venv with PyPI bpy 4.2: .ci/run makes it)")
    csv_path = tmp_path / "face.csv"
    p = subprocess.run([sys.executable, "-m", "moue", "animate", str(EXAMPLES / "anger.apml"), "-o", str(csv_path),
                        "--format", "livelink", "-q"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    script = tmp_path / "import_livelink.py"
    script.write_text(BLENDER_IMPORT)
    out = tmp_path / "keyed.json"
    p = subprocess.run([py, str(script), str(csv_path), str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    got = json.loads(out.read_text())
    import csv
    rows = list(csv.reader(open(csv_path, newline="")))
    want = np.array([[float(x) for x in r[2:54]] for r in rows[1:]])
    keyed = np.array([got["values"][n] for n in got["names"]]).T
    assert keyed.shape == want.shape == (62, 52) and got["count"] == 61
    assert np.abs(keyed - want).max() <= 1e-4


# -- an MPEG-4 .fap reader moue did not write ---------------------------------------------------------------

def read_fap_independently(text: str) -> tuple[float, np.ndarray]:
    """An MPEG-4 FAP file (ISO/IEC 14496-2 facial animation parameters, the text layout of the standard's
    reference software and of Greta): '#' comments; a header 'version name fps frames'; per frame a mask
    line of 68 bits and a
    line 'frame v v ...' with one value per set bit (FAP 1, the viseme, takes 4 and FAP 2, the expression,
    6: their selects and blends)."""
    lines = [x for x in text.splitlines() if x.strip() and not x.lstrip().startswith("#")]
    version, _name, fps, frames = lines[0].split()
    assert version == "2.1"
    out = np.zeros((int(frames), 68))
    body = lines[1:]
    assert len(body) == 2 * int(frames)
    for f in range(int(frames)):
        mask = [int(b) for b in body[2 * f].split()]
        vals = body[2 * f + 1].split()
        assert len(mask) == 68 and int(vals[0]) == f
        k = 1
        for n, bit in enumerate(mask, 1):
            if not bit:
                continue
            width = 4 if n == 1 else 6 if n == 2 else 1
            if width == 1:
                out[f, n - 1] = int(vals[k])
            k += width
        assert k == len(vals)
    return float(fps), out


def test_an_independent_fap_reader_reads_moue_exactly(tmp_path, kb):
    fap = tmp_path / "a.fap"
    p = subprocess.run([sys.executable, "-m", "moue", "animate", str(EXAMPLES / "anger.apml"), "-o", str(fap), "-q"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    fps, values = read_fap_independently(fap.read_text(encoding="ascii"))
    from moue import api
    table = api.animate(EXAMPLES / "anger.apml").table
    want = np.zeros((table.n_frames, 68))
    want[:, [n - 1 for n in table.used]] = np.rint(table.rows.T)
    assert fps == 25.0 and np.array_equal(values, want)

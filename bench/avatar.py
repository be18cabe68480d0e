"""moue's 3-D head (issue 35): the GLB's size, vertices and generation time, and the `moue view --3d` page's
frame time in headless Chromium (SwiftShader's WebGL, no GPU).

    python bench/avatar.py [--seconds 6] [--runs 5] [--shots DIR]

Prints: generation time (median of --runs, in-process, the KB loaded once), bytes, vertices, triangles,
targets; then the page played from its start for --seconds of an animation of examples/anger.apml
repeated: the intervals between drawn frames (median, 95th percentile, max), the frames later than 1.5
frame periods at 25 fps, and the 3-D draw's own time (median and max per frame). --shots DIR also
writes the head at /a/, /m/, anger's apex and a blink, front and three-quarter (docs/head3d.png is
their sheet).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=6.0)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--shots", type=Path, default=None, help="also write screenshots of the 3-D page to this folder")
    a = ap.parse_args()
    if a.shots is not None:
        shots(a.shots)
    import moue
    from moue.avatar import build, gltf
    kb = moue.load_kb()
    times = []
    for _ in range(a.runs):
        from moue.avatar import deform, head
        head.skin.cache_clear()
        deform.handles.cache_clear()
        deform.inside_parts.cache_clear()
        t = time.perf_counter()
        data = build(kb)
        times.append(time.perf_counter() - t)
    doc, _ = gltf.read_glb(data)
    n_v = n_t = 0
    for mesh in doc["meshes"]:
        for p in mesh["primitives"]:
            n_v += doc["accessors"][p["attributes"]["POSITION"]]["count"]
            n_t += doc["accessors"][p["indices"]]["count"] // 3
    targets = len(doc["meshes"][0]["extras"]["targetNames"])
    print(f"GLB: {len(data) / 1e6:.2f} MB, {n_v} vertices, {n_t} triangles, {targets} targets on "
          f"{len(doc['meshes'])} meshes; generation median {statistics.median(times):.2f} s "
          f"(min {min(times):.2f}, max {max(times):.2f}, {a.runs} runs)")
    from browser import Browser
    with tempfile.TemporaryDirectory() as d:
        words = " ".join(["<emphasis>mamma</emphasis> mostra il quadro bello."] * max(1, int(a.seconds / 2.4) + 1))
        src = Path(d) / "long.apml"
        src.write_text(f'<apml><performative type="inform"><rheme affect="anger">{words}</rheme></performative></apml>')
        page = Path(d) / "long.html"
        p = subprocess.run([sys.executable, "-m", "moue", "view", str(src), "--3d", "-o", str(page), "-q"],
                           capture_output=True, text=True)
        if p.returncode:
            print(p.stderr)
            return 1
        b = Browser(1200, 800)
        try:
            b.open(f"file://{page}")
            b.evaluate("window.__moue.intervals = []; window.__moue.late = 0; document.getElementById('play').click()")
            time.sleep(a.seconds)
            stats = b.evaluate("JSON.stringify([window.__moue.intervals, window.__moue.late, window.moue3d.drawn, "
                               "window.moue3d.maxDrawMs])")
        finally:
            b.close()
    import json
    intervals, late, drawn, max_draw = json.loads(stats)
    intervals = sorted(intervals)
    p95 = intervals[int(0.95 * (len(intervals) - 1))] if intervals else float("nan")
    print(f"page: {len(intervals)} frames drawn in {a.seconds:g} s; interval median {statistics.median(intervals):.1f} ms, "
          f"p95 {p95:.1f} ms, max {intervals[-1]:.1f} ms; {late} later than 60 ms (1.5 frames at 25 fps); "
          f"slowest 3-D draw {max_draw:.1f} ms")
    return 0


def shots(folder: Path) -> None:
    """The head of `moue view --3d examples/anger.apml` at its first /a/ and /m/, at anger's apex and in a
    blink, from the front and three-quarters (PNG, the face's canvas only)."""
    import base64
    import moue
    from browser import Browser
    folder.mkdir(parents=True, exist_ok=True)
    res = moue.animate(ROOT / "examples/anger.apml", seed=1).result
    blinks = [(i.start, i.end) for i in res.behaviour.instances if i.meaning == "blink"]
    moments = {}
    for ph in res.utt.phones:
        f = round((ph.start + ph.end) / 2 * 25)
        if ph.base in ("a", "m") and ph.base not in moments and not any(a <= f <= b for a, b in blinks):
            moments[ph.base] = f / 25 + 0.001              # a frame of its own, the eyes open
    anger = next(i for i in res.instances if i.meaning == "anger")
    moments["anger"] = (anger.start + anger.onset + anger.apex // 2) / 25 + 0.001
    blink = next((i for i in res.behaviour.instances if i.meaning == "blink"), None)
    if blink is not None:
        moments["blink"] = (blink.start + blink.onset + max(0, blink.apex // 2)) / 25 + 0.001
    with tempfile.TemporaryDirectory() as d:
        page = Path(d) / "anger.html"
        subprocess.run([sys.executable, "-m", "moue", "view", str(ROOT / "examples/anger.apml"), "--seed", "1", "--3d",
                        "-o", str(page), "-q"], check=True)
        b = Browser(1200, 800)
        try:
            for view in ("front", "three-quarter"):
                for name, t in moments.items():
                    b.open(f"file://{page}#t={t:.3f}")
                    b.evaluate(f"document.getElementById('camera').value = '{view}'; "
                               "document.getElementById('camera').onchange()")
                    r = b.evaluate("JSON.stringify(document.getElementById('face3d').getBoundingClientRect())")
                    import json
                    box = json.loads(r)
                    png = b.call("Page.captureScreenshot", session=True, format="png",
                                 clip={"x": box["x"], "y": box["y"], "width": box["width"], "height": box["height"],
                                       "scale": 0.6})["data"]
                    out = folder / f"head-{name}-{view}.png"
                    out.write_bytes(base64.b64decode(png))
                    print(f"{out}: t = {t:.3f} s")
        finally:
            b.close()
    try:
        from PIL import Image
    except ImportError:
        return
    names = [n for n in ("a", "m", "anger", "blink") if n in moments]
    rows = [[Image.open(folder / f"head-{n}-{v}.png") for n in names] for v in ("front", "three-quarter")]
    w, h = rows[0][0].size
    sheet = Image.new("RGB", (w * len(names), h * 2), "white")
    for r, row in enumerate(rows):
        for c, im in enumerate(row):
            sheet.paste(im, (c * w, r * h))
    sheet.quantize(colors=256, method=Image.Quantize.FASTOCTREE).save(folder / "head3d.png", optimize=True)
    print(f"{folder / 'head3d.png'}: /a/, /m/, anger's apex, a blink; front and three-quarter")


if __name__ == "__main__":
    sys.exit(main())

"""Benchmark of the player: `moue view` (HTML) and `moue render` (MP4), and the page in Chromium.

    python bench/view.py            # needs Debian's chromium for the page part (skipped without it)

Prints: the time to build the page of a 1-minute and a 10-minute utterance (after the animation) and the
page's size; MP4 render speed (frames/s) at 480 px; in headless Chromium, the page's draw time per frame
and the rAF intervals while it plays 10 s of the 1-minute page (frames later than 1.5 frame periods are
counted as dropped).
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from animate import document  # noqa: E402  (bench/animate.py: the same long documents)

from moue import faps  # noqa: E402
from moue.pipeline import animate  # noqa: E402
from moue.apml.parse import parse_apml  # noqa: E402
from moue.apml.timing import apply_doc_pauses  # noqa: E402
from moue.kb.load import load_kb  # noqa: E402
from moue.player.page import page_data, render_page  # noqa: E402
from moue.player.show import from_result  # noqa: E402
from moue.speech.builtin import text_to_utterance  # noqa: E402


def build(kb, minutes: float, tmp: Path):
    path = tmp / f"d{minutes}.apml"
    path.write_text(document(minutes), encoding="utf-8")
    doc = parse_apml(path)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, str(path)), doc, lk)
    res = animate(kb, utt, doc)
    return from_result(res, doc)


def page(show) -> str:
    names = {faps.BY_NUMBER[n].name: show.values[:, n - 1] for n in show.used if n > 2}
    data, blob = page_data(show.values, show.fps, title=show.title, tiers=show.tiers, faps=names,
                           curves=show.curves)
    return "".join(render_page(data, blob, show.wav))


def main() -> None:
    kb = load_kb()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        pages = {}
        for minutes in (1, 10):
            show = build(kb, minutes, tmp)
            t = time.perf_counter()
            html = page(show)
            dt = time.perf_counter() - t
            pages[minutes] = tmp / f"p{minutes}.html"
            pages[minutes].write_text(html, encoding="utf-8")
            print(f"view, {minutes:2d} min ({show.n_frames} frames): page built in {dt:.2f} s, "
                  f"{len(html) / 1e6:.2f} MB")
        show = build(kb, 0.5, tmp)
        from moue.player.video import write_video
        t = time.perf_counter()
        write_video(show, tmp / "r.mp4", 480, None, lambda k: None, ".mp4")
        dt = time.perf_counter() - t
        print(f"render, MP4 480 px: {show.n_frames} frames in {dt:.2f} s = {show.n_frames / dt:.0f} frames/s")
        try:
            from browser import CHROMIUM, Browser
        except ImportError:
            CHROMIUM = None
        if not CHROMIUM:
            print("page in Chromium: skipped (no chromium)")
            return
        b = Browser(1200, 1300)
        try:
            b.open(pages[1].as_uri())
            b.evaluate("document.getElementById('play').click()")
            b.evaluate("new Promise(r => setTimeout(r, 10000))", timeout=30)
            stats = b.evaluate("({n: __moue.drawn, max: __moue.maxDrawMs, late: __moue.late, iv: __moue.intervals})")
            iv = stats["iv"][1:]
            print(f"page in Chromium (1-min page, 10 s of playback): {stats['n']} frames drawn, slowest draw "
                  f"{stats['max']:.1f} ms; rAF interval median {statistics.median(iv):.1f} ms, p99 "
                  f"{sorted(iv)[int(len(iv) * 0.99)]:.1f} ms; {stats['late']} later than 60 ms (dropped at 25 fps)")
        finally:
            b.close()


if __name__ == "__main__":
    main()

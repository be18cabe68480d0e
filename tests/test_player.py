"""The player (issue 15): one geometry behind the page, the video and the contact sheet; the page in a
real headless Chromium; the video checked through the ffmpeg of imageio-ffmpeg."""

from __future__ import annotations

import io
import shutil
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as hs

from conftest import EXAMPLES
from moue import faps
from moue.pipeline import animate
from moue.player.geometry import MNS0, geometry
from moue.player.raster import Painter
from moue.speech.builtin import text_to_utterance

HAS_FESTIVAL = shutil.which("festival") is not None
LIP_SHAPES = ("mouth", "upper lip", "lower lip", "left eye", "right eye")


def moue(*args):
    p = subprocess.run([sys.executable, "-m", "moue", *map(str, args)], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def frames_of(kb, text, emotion=None):
    utt = text_to_utterance(kb.language("it"), text, "<t>")
    return utt, animate(kb, utt, None, fps=25, emotion=emotion)


# -- geometry ------------------------------------------------------------------------------------------

def test_jaw_opening_moves_the_chin_by_its_fapu_in_pixels():
    v = np.zeros((2, 68))
    v[1, 2] = 512                                         # open_jaw: half an MNS0
    geo = geometry(v)
    chin = geo.shapes["head"][:, 12]                      # 2.1, the bottom of the chin
    assert chin[0, 1] - chin[1, 1] == pytest.approx(512 * MNS0 / 1024)
    painter = Painter(480)
    (_, y0), = painter.px(chin[:1], k=1)
    (_, y1), = painter.px(chin[1:], k=1)
    assert y1 - y0 == pytest.approx(512 * MNS0 / 1024 * painter.scale)     # pixels, y down
    teeth = geo.shapes["lower teeth"][:, 0, 1]
    assert teeth[0] - teeth[1] == pytest.approx(0.9 * 512 * MNS0 / 1024)


def _crossings(polys: np.ndarray) -> np.ndarray:
    """Per frame, the proper crossings between non-adjacent edges of closed polygons (F, n, 2);
    touching (the lips at a closure) is allowed."""
    a = np.asarray(polys, float)
    b = np.roll(a, -1, axis=1)
    n = a.shape[1]

    def cross(u, v):
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]
    ai, bi = a[:, :, None], b[:, :, None]
    aj, bj = a[:, None, :], b[:, None, :]
    d1, d2 = cross(bi - ai, aj - ai), cross(bi - ai, bj - ai)
    d3, d4 = cross(bj - aj, ai - aj), cross(bj - aj, bi - aj)
    hit = (d1 * d2 < -1e-9) & (d3 * d4 < -1e-9)
    i, j = np.indices((n, n))
    far = (j >= i + 2) & ~((i == 0) & (j == n - 1))
    return (hit & far).sum(axis=(1, 2))


def _check(geo):
    for name in LIP_SHAPES:
        bad = np.flatnonzero(_crossings(geo.shapes[name]))
        assert bad.size == 0, (name, bad[:5])
    mouth = geo.shapes["mouth"]
    k = mouth.shape[1] // 2
    assert np.all(mouth[:, k:, 1][:, ::-1] <= mouth[:, :k, 1] + 1e-9)        # the lips never cross
    ul, ll = geo.shapes["upper lip"], geo.shapes["lower lip"]
    k = ul.shape[1] // 2
    assert np.all(ul[:, :k, 1] >= ll[:, :k, 1] - 1e-9)                       # outer upper above outer lower


def test_lip_contours_never_cross_on_the_examples(kb):
    for text in ("la mamma mostra il quadro bello", "ufo, idee, pipa, bambù", "sbrigati!"):
        for emotion in ("neutral", "joy", "anger", "disgust", "surprise"):
            _, res = frames_of(kb, text, emotion)
            _check(geometry(res.values))


@given(hs.lists(hs.tuples(hs.integers(3, 68), hs.integers(-faps.FAP_LIMIT, faps.FAP_LIMIT)), min_size=1,
                max_size=40))
def test_lip_contours_never_cross_for_any_fap_values(changes):
    v = np.zeros((1, 68))
    for n, x in changes:
        v[0, n - 1] = x
    _check(geometry(v))


def test_bilabials_close_the_lips(kb):
    utt, res = frames_of(kb, "la mamma porta la pipa e il babbo beve")
    geo = geometry(res.values)
    mouth = geo.shapes["mouth"]
    k = mouth.shape[1] // 2
    gap = (mouth[:, :k, 1] - mouth[:, k:, 1][:, ::-1]).max(axis=1)           # widest opening per frame
    bilabials = [p for p in utt.phones if p.base in ("m", "p", "b")]
    assert len(bilabials) >= 8
    for p in bilabials:
        f0, f1 = int(np.floor(p.start * 25)), int(np.ceil(p.end * 25))
        assert gap[f0:f1 + 1].min() < 0.05, p                                # touching (mm)
    vowels = [p for p in utt.phones if p.base == "a"]
    assert min(gap[int(round((p.start + p.end) / 2 * 25))] for p in vowels) > 3.0


def test_protrusion_tells_u_from_i(kb):
    utt, res = frames_of(kb, "ufo idee")
    geo = geometry(res.values)
    mid = {p.symbol: int(round((p.start + p.end) / 2 * 25)) for p in utt.phones}
    lips = geo.shapes["profile lips"]
    assert lips[mid["u1"], :, 0].max() > lips[mid["i"], :, 0].max() + 2       # the side view: forward
    assert geo.protrusion[mid["u1"]] > geo.protrusion[mid["i"]] + 2.5


def test_head_rotation_turns_the_face():
    v = np.zeros((4, 68))
    v[1, 47], v[2, 48], v[3, 49] = 10000, 10000, 10000      # pitch down, yaw left, roll right: 0.1 rad
    geo = geometry(v)
    nose = geo.shapes["nose"][:, 6]                           # the nose tip
    assert nose[1, 1] < nose[0, 1] - 2                        # pitch down: the nose goes down
    assert nose[2, 0] > nose[0, 0] + 2                        # yaw to the face's left: +x
    top = geo.shapes["head"][:, 0]
    assert top[3, 0] < top[0, 0] - 5                         # roll to its right: the top goes to -x


# -- the page, in a real browser -------------------------------------------------------------------------

def _page(tmp_path, name, *args):
    out = tmp_path / f"{name}.html"
    code, _, err = moue("view", *args, "-o", out, "-q")
    assert code == 0, err
    return out


def _pixels(png: bytes) -> np.ndarray:
    from PIL import Image
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def _mouth_dark(img: np.ndarray) -> int:
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return int(((abs(r - 0x3d) < 12) & (abs(g - 0x10) < 12) & (abs(b - 0x16) < 12)).sum())


def _corner_rows(img: np.ndarray) -> float:
    """Mean screen row of the outermost lip-coloured columns (the mouth corners)."""
    r, g = img[..., 0], img[..., 1]
    lip = (r - g > 70) & (r > 120)
    cols = np.flatnonzero(lip.any(axis=0))
    ys = [np.flatnonzero(lip[:, c]).mean() for c in (cols[0], cols[-1])]
    return float(np.mean(ys))


def test_page_shows_open_a_and_closed_m(kb, browser, tmp_path):
    text = "mamma"
    page = _page(tmp_path, "m", "--text", text)
    utt = text_to_utterance(kb.language("it"), text, "<t>")
    ph = [p for p in utt.phones if p.base != "pause"]
    a = next(p for p in ph if p.symbol == "a1")
    m = next(p for p in ph if p.base == "m" and p.start > a.start)
    shots = {}
    for name, t in (("a", (a.start + a.end) / 2), ("m", (m.start + m.end) / 2)):
        browser.open(f"{page.as_uri()}#t={t:.3f}")
        assert browser.evaluate("__moue.frame") == int(np.floor(t * 25 + 1e-6))
        shots[name] = _pixels(browser.screenshot())[:700]
    assert _mouth_dark(shots["a"]) > 4 * max(1, _mouth_dark(shots["m"]))
    # the page loads nothing but itself (a #t= change is a same-document navigation)
    assert {u for u in browser.requests() if not u.startswith("data:")} == {page.as_uri()}
    assert browser.console_errors() == []


def test_page_joy_raises_the_corners(browser, tmp_path):
    doc = '<apml><rheme{}>la luna sorride a tutti</rheme></apml>'
    for name, attr in (("neutral", ""), ("joy", ' affect="joy"')):
        (tmp_path / f"{name}.apml").write_text(doc.format(attr))
    rows = {}
    for name in ("neutral", "joy"):
        page = _page(tmp_path, name, tmp_path / f"{name}.apml")
        browser.open(f"{page.as_uri()}#t=0.9")
        shot = _pixels(browser.screenshot())
        rows[name] = _corner_rows(shot[300:700, 320:760])          # the face, left of the profile inset
    assert rows["joy"] < rows["neutral"] - 2                 # higher on the screen
    assert browser.console_errors() == []


def test_page_plays_silently_at_real_speed(browser, tmp_path):
    page = _page(tmp_path, "s", EXAMPLES / "anger.apml")
    browser.open(page.as_uri())
    browser.evaluate("document.getElementById('play').click()")
    t = browser.evaluate("new Promise(r => setTimeout(() => r(__moue.t), 1000))")
    assert 0.7 < t < 1.3                                      # wall-clock speed without audio
    assert browser.evaluate("__moue.playing") is True
    browser.evaluate("document.getElementById('play').click()")
    f = browser.evaluate("__moue.frame")
    browser.evaluate("document.getElementById('next').click()")
    assert browser.evaluate("__moue.frame") == f + 1


def test_page_of_a_fap_file_and_a_wav(tmp_path, browser):
    import wave
    fap = tmp_path / "a.fap"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", fap)[0] == 0
    wav = tmp_path / "a.wav"
    with wave.open(str(wav), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(16000)
        w.writeframes(b"\0\0" * int(16000 * 62 / 25))
    out = tmp_path / "f.html"
    code, _, err = moue("view", fap, "--wav", wav, "-o", out)
    assert code == 0 and err == f"moue view: {out}: 62 frames at 25 fps (2.44 s), with audio\n"
    browser.open(out.as_uri() + "#t=2")
    assert browser.evaluate("!!document.getElementById('audio')") is True
    assert browser.evaluate("__moue.frame") == 50
    assert browser.console_errors() == []


# -- the video ----------------------------------------------------------------------------------------------

def test_render_mp4_is_frame_exact(tmp_path):
    from moue.player.video import probe
    out = tmp_path / "a.mp4"
    code, _, err = moue("render", EXAMPLES / "anger.apml", "-o", out, "--width", "240")
    assert code == 0 and err == f"moue render: {out}: 62 frames at 25 fps (2.44 s), silent (--speech espeak or --speech festival gives it a voice)\n"
    info = probe(out)
    assert (info["frames"], info["fps"], info["audio"]) == (62, 25.0, None)


@pytest.mark.skipif(not HAS_FESTIVAL, reason="needs Festival (.ci/run installs it)")
def test_render_with_festival_muxes_the_audio(tmp_path):
    from moue.player.show import wav_duration
    from moue.player.video import probe
    wav = tmp_path / "a.wav"
    assert moue("animate", EXAMPLES / "anger.apml", "--speech", "festival", "-o", tmp_path / "a.fap",
                "--wav", wav)[0] == 0
    out = tmp_path / "a.webm"
    code, _, err = moue("render", EXAMPLES / "anger.apml", "--speech", "festival", "-o", out, "--width", "160")
    assert code == 0 and err.endswith(", with audio\n")
    info = probe(out)
    seconds = wav_duration(wav.read_bytes(), "a.wav")
    n = int(err.split(": ")[2].split()[0])
    assert info["frames"] == n and info["fps"] == 25.0
    assert abs(info["audio"] - seconds) < 0.05


def test_render_gif_and_preview_draw_the_same_face(tmp_path):
    from PIL import Image
    fap = tmp_path / "a.fap"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", fap)[0] == 0
    gif = tmp_path / "a.gif"
    assert moue("render", fap, "-o", gif, "--width", "200", "-q")[0] == 0
    im = Image.open(gif)
    assert im.n_frames == 62 and im.info["duration"] == 40
    sheet = tmp_path / "s.png"
    assert moue("preview", fap, "-o", sheet) == (0, "", f"moue preview: {sheet}: 62 of 62 frames\n")
    assert Image.open(sheet).size[0] > 800


# -- bad input ---------------------------------------------------------------------------------------------

def test_view_bad_inputs_are_located_and_write_nothing(tmp_path):
    bad = tmp_path / "bad.fap"
    bad.write_text("2.1 x 25\n")
    out = tmp_path / "o.html"
    assert moue("view", bad, "-o", out) == (1, "", f"{bad}:1:1: IN002 expected the header 'VERSION NAME FPS "
                                                   "NFRAMES'\n")
    notwav = tmp_path / "n.wav"
    notwav.write_text("hello")
    code, _, err = moue("view", EXAMPLES / "anger.apml", "--wav", notwav, "-o", out)
    assert code == 1 and err.startswith(f"{notwav}: IN001 not a WAV file: no RIFF WAVE header") and err.count("\n") == 1
    assert not out.exists()
    code, _, err = moue("render", EXAMPLES / "anger.apml", "-o", tmp_path / "nodir" / "x.mp4")
    assert (code, err) == (2, f"{tmp_path / 'nodir' / 'x.mp4'}: IN001 cannot write: the folder "
                              f"'{tmp_path / 'nodir'}' does not exist\n")
    assert moue("render", EXAMPLES / "anger.apml", "-o", tmp_path / "x.avi")[2] == (
        f"{tmp_path / 'x.avi'}: IN010 cannot tell the format from '.avi'; use .mp4, .webm or .gif\n")
    assert list(tmp_path.iterdir()) == [bad, notwav] or sorted(tmp_path.iterdir()) == sorted([bad, notwav])


def test_view_warns_when_the_audio_length_differs(tmp_path):
    import wave
    wav = tmp_path / "short.wav"
    with wave.open(str(wav), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(16000)
        w.writeframes(b"\0\0" * 16000)
    out = tmp_path / "o.html"
    code, _, err = moue("view", EXAMPLES / "anger.apml", "--wav", wav, "-o", out)
    assert code == 0 and err.splitlines()[0] == (f"{wav}:1:1: warning: the audio lasts 1.000 s, the animation "
                                                 "2.440 s (62 frames at 25 fps)")


def test_render_can_leave_out_the_caption_and_the_lip_profile(tmp_path):
    """Issue 34 item 6: --no-caption and --no-profile; the face alone fills the width."""
    from PIL import Image
    sizes, corners = {}, {}
    for name, extra in (("both", []), ("bare", ["--no-caption", "--no-profile"])):
        out = tmp_path / f"{name}.gif"
        code, _, err = moue("render", EXAMPLES / "anger.apml", "-o", out, "--width", "300", *extra)
        assert code == 0, err
        im = Image.open(out)
        im.seek(30)
        rgb = np.asarray(im.convert("RGB")).astype(int)
        sizes[name] = rgb.shape[:2]
        corners[name] = int((np.abs(rgb[:14, :60] - rgb[0, 0]).sum(axis=2) > 60).sum())   # caption ink
    assert sizes["both"][1] == sizes["bare"][1] == 300
    assert sizes["bare"][0] > 1.2 * sizes["both"][0]               # no inset: the face is drawn larger
    assert corners["both"] > 20 and corners["bare"] == 0


def test_page_fits_a_laptop_screen_and_keeps_behaviours_apart(browser, tmp_path):
    """Issue 34 item 6: at 1366x768 the face and every tier are on the first screen (side by side), at 800 px
    wide the tiers start on it (a smaller face above them); the style's blinks and nods are on a tier of
    their own, so the tags' expressions all show."""
    page = _page(tmp_path, "lay", EXAMPLES / "anger.apml")
    rect = ("(() => { const r = (id) => document.getElementById(id).getBoundingClientRect(); "
            "const f = r('face'), t = r('tiers'); return [__moue.layout, f.top, f.bottom, f.right, t.left, t.top, "
            "t.bottom, t.right]; })()")
    for (w, h), want in (((1366, 768), "side"), ((800, 900), "stacked"), ((1200, 1300), "stacked")):
        browser.open(page.as_uri() + f"#t=1.1&{w}")
        browser.resize(w, h)
        layout, ftop, fbottom, fright, tleft, ttop, tbottom, tright = browser.evaluate(rect)
        assert layout == want, (w, h, layout)
        assert tright <= w and fbottom <= h + 1, (w, h, fbottom)
        if want == "side":
            assert tleft >= fright and tbottom <= h, (w, h, tbottom)      # all the tiers on the first screen
        else:
            assert ttop >= fbottom and ttop < h - 150, (w, h, ttop)       # the tiers start on it
    browser.resize(1200, 1300)
    tiers = browser.evaluate("[D.tiers.expressions.map((e) => e[0]), D.tiers.behaviour.map((b) => b[0])]")
    assert tiers[0] == ["anger", "eyebrows_raise", "joy", "emphasis"]     # the tags' expressions only
    assert tiers[1] and set(tiers[1]) <= {"blink", "head_nod", "look_away", "look_at", "head_idle"}, tiers[1]
    assert browser.console_errors() == []

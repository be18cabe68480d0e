"""The composed face as a person sees it (issue 30): the paper's own example and a grid of emotions,
intensities and sentences, through the whole pipeline (APML -> timing -> lips + expressions -> FAPs),
checked frame by frame on the FAP values a player draws."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import EXAMPLES
from moue import faps
from moue.apml.parse import parse_apml
from moue.apml.timing import apply_doc_pauses
from moue.face.compose import speaking_curve
from moue.pipeline import animate
from moue.player.geometry import FAPU, LOWER_LIP, UPPER_LIP
from moue.speech.builtin import text_to_utterance

BROWS = [faps.resolve(n).number for n in ("raise_l_i_eyebrow", "raise_r_i_eyebrow", "raise_l_m_eyebrow",
                                          "raise_r_m_eyebrow", "raise_l_o_eyebrow", "raise_r_o_eyebrow")]
# the mouth FAPs the lip model owns while speaking (expressions/face.yaml `mouth: ... speech`); the corner
# raise stays the expression's (the lip model carries about 1-2 FAPU of it: a smile would vanish)
MOUTH = [n for n in range(3, 61) if (faps.BY_NUMBER[n].name in {"open_jaw", "push_b_lip", "push_t_lip"}
                                     or "lip" in faps.BY_NUMBER[n].name)
         and not faps.BY_NUMBER[n].name.startswith(("raise_l_cornerlip", "raise_r_cornerlip"))]


def test_the_mouth_faps_of_the_test_are_the_speech_policy_ones(kb):
    owned = {faps.resolve(k).number for k, p in kb.face.mouth.items() if p == "speech"}
    assert set(MOUTH) <= owned


def run(kb, path, **options):
    doc = parse_apml(path)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, str(path)), doc, lk)
    return animate(kb, utt, doc, **options)


def apex_frames(inst) -> np.ndarray:
    env = inst.envelope()
    return inst.start + np.flatnonzero(env >= 1.0 - 1e-12)


def test_anger_keeps_its_brows_at_its_apex(kb):
    """Paper §5's example: the theme's belief relation (gen-spec: raised brows) does not turn anger's
    frown into surprise: at every frame of anger's apex each brow FAP has the sign of anger's entry."""
    res = run(kb, EXAMPLES / "anger.apml")
    anger = next(i for i in res.instances if i.meaning == "anger")
    frames = apex_frames(anger)
    assert len(frames) >= anger.apex == 6
    for n in BROWS:
        if anger.values.get(n):
            got = res.table.row(n)[frames]
            assert (np.sign(got) == np.sign(anger.values[n])).all(), (faps.BY_NUMBER[n].name, got)
    assert (res.table.row(33)[frames] == anger.values[33]).all()          # anger's own value: nothing added


def test_a_belief_relation_raises_the_brows_where_no_affect_is_on(kb, tmp_path):
    doc = tmp_path / "g.apml"
    doc.write_text('<apml><performative type="inform"><theme belief-relation="gen-spec">la mamma mostra il '
                   'quadro alla nonna <emphasis affect="anger">bello</emphasis></theme></performative></apml>')
    res = run(kb, doc)
    gen = next(i for i in res.instances if i.meaning == "eyebrows_raise")
    anger = next(i for i in res.instances if i.meaning == "anger")
    before = np.arange(gen.start, anger.start)
    gen_env = np.zeros(res.table.n_frames)
    e = gen.envelope()
    gen_env[gen.start:gen.start + len(e)] = e[: res.table.n_frames - gen.start]
    full = before[gen_env[before] >= 1.0]
    assert len(full) > 5 and (res.table.row(33)[full] == gen.values[33]).all()      # the raise, fully
    for f in apex_frames(anger):
        assert res.table.row(33)[f] == anger.values[33]                               # the frown wins


def test_the_lip_model_alone_moves_the_mouth_while_speaking(kb):
    res = run(kb, EXAMPLES / "anger.apml")
    s = speaking_curve(res.lips, kb.face)
    speaking = np.flatnonzero(s >= 1.0)
    assert len(speaking) > 40
    lips = res.lips.fap_table
    c = kb.face.contours                     # the declared contour rule may hold an outer point back
    held = {faps.resolve(p.outer).number: (faps.resolve(p.inner).number, (p.thickness - c.min_lip) / (c.mns_mm / 1024))
            for p in c.pairs}
    tension = {faps.resolve(k).number: v for k, v in kb.face.speaking.tension.faps.items()}
    assert set(tension) == {51, 55, 56}                        # the outer upper lip's base tension
    for n in MOUTH:
        if n in res.table.used:
            want = lips.row(n)[speaking] + tension.get(n, 0.0)
            if n in held:
                inner, allowance = held[n]
                want = np.minimum(want, lips.row(inner)[speaking] + allowance)
            assert np.allclose(res.table.row(n)[speaking], want), faps.BY_NUMBER[n].name


def test_an_expression_shows_its_mouth_in_a_pause(kb, tmp_path):
    doc = tmp_path / "p.apml"
    doc.write_text('<apml><theme affect="joy">la mamma <pause sec="1.2"/> e il papà</theme></apml>')
    res = run(kb, doc)
    joy = next(i for i in res.instances if i.meaning == "joy")
    opening = faps.resolve("raise_b_midlip").number          # joy's lower lip raise: a `speech` FAP
    s = speaking_curve(res.lips, kb.face)
    silent = np.flatnonzero(s == 0.0)
    speaking = np.flatnonzero(s == 1.0)
    lips = res.lips.fap_table.row(opening)
    assert len(silent) > 10 and joy.values.get(opening, 0) > 0
    assert np.allclose((res.table.row(opening) - lips)[silent].max(), joy.values[opening])   # all of it
    assert np.allclose(res.table.row(opening)[speaking], lips[speaking])                    # none of it


def _crossing_frames(table) -> int:
    """Frames where an outer lip contour point lies inside the inner one in the MPEG-4 neutral face
    (player/geometry's lip thickness): upper lip, outer moving down past the inner by more than the lip's
    thickness; lower lip, outer moving up past the inner by more than its thickness."""
    mns = FAPU["MNS"]
    bad = np.zeros(table.n_frames, bool)
    for inner, outer, thick in (("lower_t_midlip", "lower_t_midlip_o", UPPER_LIP[0]),
                                ("lower_t_lip_lm", "lower_t_lip_lm_o", UPPER_LIP[1]),
                                ("lower_t_lip_rm", "lower_t_lip_rm_o", UPPER_LIP[1])):
        d = table.row(faps.resolve(outer).number) - table.row(faps.resolve(inner).number)
        bad |= d * mns >= thick
    for inner, outer, thick in (("raise_b_midlip", "raise_b_midlip_o", LOWER_LIP[0]),
                                ("raise_b_lip_lm", "raise_b_lip_lm_o", LOWER_LIP[1]),
                                ("raise_b_lip_rm", "raise_b_lip_rm_o", LOWER_LIP[1])):
        d = table.row(faps.resolve(outer).number) - table.row(faps.resolve(inner).number)
        bad |= d * mns >= thick
    return int(bad.sum())


@pytest.mark.parametrize("emotion", ["anger", "joy", "sadness", "disgust", "fear", "surprise"])
@pytest.mark.parametrize("intensity", [0.25, 1.0, 1.5, 2.0])
def test_lip_contours_never_cross_in_the_faps(kb, tmp_path, emotion, intensity):
    doc = tmp_path / "d.apml"
    doc.write_text(f'<apml><theme affect="{emotion}" intensity="{intensity}">la mamma mostra il quadro '
                   '<pause sec="0.6"/> ufo, idee, pipa</theme></apml>')
    assert _crossing_frames(run(kb, doc).table) == 0          # (FapTable.row: 0 for a FAP nobody drives)


def test_the_examples_have_no_crossing_frames(kb):
    for path in sorted(EXAMPLES.glob("*.apml")):
        assert _crossing_frames(run(kb, path).table) == 0, path.name


def _frames(path) -> list:
    from PIL import Image
    im = Image.open(path)
    out = []
    while True:
        out.append(np.asarray(im.convert("RGB")).astype(int))
        try:
            im.seek(im.tell() + 1)
        except EOFError:
            return out


def test_the_readme_clip_is_what_moue_draws_now(tmp_path):
    """docs/anger.gif is made by docs/pictures.py; a change that moves the face makes it stale: this fails
    until the script is run again (pixels that differ strongly, not the palette's rounding)."""
    import subprocess
    import sys

    from conftest import ROOT
    sys.path.insert(0, str(ROOT / "docs"))
    from pictures import COMMANDS
    args = [a if a != "docs/anger.gif" else str(tmp_path / "a.gif") for a in COMMANDS[0]]
    subprocess.run([sys.executable, "-m", "moue", *args, "--kb", "shipped", "-q"], cwd=ROOT, check=True)
    now, shipped = _frames(tmp_path / "a.gif"), _frames(ROOT / "docs" / "anger.gif")
    assert len(now) == len(shipped) == 62
    worst = max(int((np.abs(a - b).max(axis=-1) > 60).sum()) for a, b in zip(now, shipped))
    assert worst <= 20, f"docs/anger.gif is stale ({worst} pixels differ): run python docs/pictures.py"


# -- qualifiers and rate (issue 30 items 4-5) -------------------------------------------------------------

def _lips_of(kb, tmp_path, body):
    doc = tmp_path / "q.apml"
    doc.write_text(body)
    return run(kb, doc).lips


@pytest.mark.parametrize("emotion", ["sadness", "anger"])
def test_qualifiers_follow_the_emotion_weight(kb, tmp_path, emotion):
    """Tension and articulation move by each emotion's coefficient x intensity: intensity 0 changes
    nothing, more intensity more (monotone), and no step where the emotion becomes dominant."""
    from moue.kb.model.names import PARAMS
    U, L = PARAMS.index("ULH"), PARAMS.index("LLH")
    text = "la mamma va a Roma"

    def opening(st):
        o = st.curves[:, U] + st.curves[:, L]
        return round(float(o.max()), 6), round(float(o.min()), 6)
    neutral = opening(_lips_of(kb, tmp_path, f"<apml><theme>{text}</theme></apml>"))
    got = [opening(_lips_of(kb, tmp_path, f'<apml><theme affect="{emotion}" intensity="{i}">{text}</theme></apml>'))
           for i in (0, 0.2, 0.5, 1.0, 1.5)]
    assert got[0] == neutral
    comp = [g[1] for g in got]                  # the deepest compression (below 0) of the bilabials
    assert comp == sorted(comp, reverse=(emotion == "anger"))          # anger presses more, sadness less
    doc = tmp_path / "o.apml"
    doc.write_text(f'<apml><theme affect="{emotion}" onset="40">{text} e poi a Milano</theme></apml>')
    res = run(kb, doc)
    st, inst = res.lips, next(i for i in res.instances if i.emotion == emotion)
    column = 0 if emotion == "anger" else 2                 # anger: tension (compression); sadness: amplitude
    centres = 0.5 * (st.start + st.end)
    onset = (centres > inst.start / 25) & (centres < (inst.start + inst.onset) / 25) & ~st.is_pause
    f = st.qualifier_factors[onset, column]
    full = np.abs(st.qualifier_factors[:, column] - 1.0).max()
    assert len(f) >= 6 and full > 0
    assert np.all(np.diff(np.abs(f - 1.0)) >= -1e-12)            # rises over the onset
    assert np.abs(np.diff(f)).max() < 0.35 * full                # no step where the emotion becomes dominant


def test_normal_speech_is_normal_rate(kb):
    """The normal rate is measured as an utterance's is (pauses left out): the built-in model's speech of
    bench/normal_rate.py's sentences gets a speech-rate factor within 1.00 +- 0.02 (Festival's: 1.000)."""
    import sys

    from conftest import ROOT
    from moue.lips.speech_rate import factor_at
    sys.path.insert(0, str(ROOT / "bench"))
    from normal_rate import sentences, speech
    lk = kb.language("it")
    n = secs = 0.0
    for text in sentences():
        k, s = speech(text_to_utterance(lk, text))
        n, secs = n + k, secs + s
    ratio = n / secs / lk.manifest.speech_rate.normal
    assert abs(float(factor_at(kb.qualifiers.speech_rate.points, ratio)) - 1.0) <= 0.02, ratio


def test_a_opens_at_any_intensity_and_a_large_one_is_a_located_warning(kb, tmp_path, run_cli=None):
    """Issue 30 item 6: the lips follow an intensity up to rules/emotions.yaml intensity_max (2); joy at 5
    and at 10 closed /'aba/'s /a/ before (0.00 mm): now it opens as at 2, and the CLI says so, located."""
    from moue.kb.model.names import PARAMS
    from moue.lips.emotion_course import course
    from moue.lips.run import run_lips
    from moue.speech.timing import read_timing
    utt = read_timing(kb, EXAMPLES / "aba.tsv", "it")
    u, lo = PARAMS.index("ULH"), PARAMS.index("LLH")
    peaks = [float((lambda st: (st.curves[:, u] + st.curves[:, lo]).max())(
        run_lips(kb, utt, course=course(kb, utt, None, "joy", x, 25.0)))) for x in (1.0, 2.0, 5.0, 10.0)]
    assert peaks[0] >= peaks[1] > 5.0 and peaks[1] == peaks[2] == peaks[3]
    doc = tmp_path / "j.apml"
    doc.write_text('<apml><theme affect="joy" intensity="5">aba</theme></apml>')
    import subprocess
    import sys
    p = subprocess.run([sys.executable, "-m", "moue", "animate", str(doc), "-o", str(tmp_path / "j.fap")],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and p.stderr.splitlines()[0] == (
        f"{doc}:1:27: warning: intensity 5 is above the 2 the lips follow (rules/emotions.yaml intensity_max): "
        "the lips show 2, the face the full 5")


@pytest.mark.parametrize("rate", [8, 12, 16])
@pytest.mark.parametrize("emotion", ["anger", "joy", "sadness", "disgust", "fear", "surprise"])
def test_the_whole_face_at_three_rates(kb, tmp_path, rate, emotion):
    """Frame by frame through the pipeline (issue 30 item 7): no crossing contour, the lips closed at
    every bilabial, open at every /a/, the brows of the affect's sign at its apex (gen-spec on the same
    span), at 8, 12 and 16 phones/s, with the default agent style and without one."""
    from moue.kb.model.names import PARAMS
    u, lo = PARAMS.index("ULH"), PARAMS.index("LLH")
    doc = tmp_path / "w.apml"
    doc.write_text(f'<apml><theme belief-relation="gen-spec" affect="{emotion}" intensity="1.5" x-rate="{rate}">'
                   'la mamma ama papà <pause sec="0.4"/> il babbo mangia la pasta</theme></apml>')
    for style in ("default", "none"):
        res = run(kb, doc, style=style)
        assert _crossing_frames(res.table) == 0
        st, utt = res.lips, res.utt
        opening = st.curves[:, u] + st.curves[:, lo]
        for p in utt.phones:
            frames = np.flatnonzero((st.frames >= p.start) & (st.frames < p.end))
            if not len(frames):
                continue
            if p.base in ("m", "p", "b"):
                assert opening[frames].min() <= 0, (p, style)
            if p.base == "a":
                assert opening[frames].max() > 3.0, (p, style, opening[frames])
        affect = next(i for i in res.instances if i.emotion == emotion)
        apex = apex_frames(affect)
        for n in BROWS:
            if affect.values.get(n):
                assert (np.sign(res.table.row(n)[apex]) == np.sign(affect.values[n])).all(), (n, style)


def test_the_outer_upper_lip_carries_a_base_tension_while_speaking(kb):
    """Issue 30 item 3: while speaking, the outer upper lip sits the declared 48.5 FAPU below where the
    lip model's gains put it (Greta's fit F51 = 0.89 F4 + 48.5: docs/sources.md), fading in and out with
    the speaking curve; at rest both contours are where the lip model leaves them."""
    res = run(kb, EXAMPLES / "anger.apml", style="none")
    s = speaking_curve(res.lips, kb.face)
    f51 = res.table.row(51) - res.lips.fap_table.row(51)
    inner = res.table.row(4)
    c = kb.face.contours
    pair = next(p for p in c.pairs if p.outer == "lower_t_midlip_o")
    free = res.lips.fap_table.row(51) + 48.5 * s <= inner + (pair.thickness - c.min_lip) / (c.mns_mm / 1024)
    speaking = (s >= 1.0) & free
    assert speaking.sum() > 40
    assert np.allclose(f51[speaking], 48.5, atol=1e-3)
    assert np.allclose(f51[s == 0.0], 0.0) and (s == 0.0).sum() > 5
    fading = (s > 0) & (s < 1) & free
    assert fading.any() and np.allclose(f51[fading], 48.5 * s[fading], atol=1e-3)
    assert np.abs(np.diff(f51)).max() <= 48.5 / (kb.face.speaking.crossfade * 25) + 1e-3     # no jump


def test_a_caller_that_only_writes_lets_the_lip_faps_go_and_gets_the_same_face(kb):
    """`moue animate` and batch items hand the lip FAPs to the composition, which lets them go once
    placed, and the curves once the lip FAPs are made (outputs_only); the Python API keeps both for
    inspection and the player. Same composed face, bit for bit."""
    kept = run(kb, EXAMPLES / "anger.apml")
    lean = run(kb, EXAMPLES / "anger.apml", outputs_only=True)
    assert kept.lips.fap_table is not None and lean.lips.fap_table is None
    assert kept.table.used == lean.table.used and np.array_equal(kept.table.ints(), lean.table.ints())
    assert kept.lips.curves.shape == (kept.table.n_frames, 7) and lean.lips.curves is None
    assert kept.lips.gains is None and lean.lips.gains is None      # (they are in the lip FAPs)


def test_outputs_are_composed_in_blocks_of_frames_as_the_whole_table_rounded(kb, monkeypatch):
    """`moue animate` composes the timeline BLOCK frames at a time and keeps it as written
    (WrittenTable): with blocks of 7 frames (boundaries every 7 frames, inside the sentence's
    expressions, blinks and closures), the integers are the whole composition's rounded, and the .fap,
    JSON and CSV texts are byte for byte the same."""
    from moue.face import compose as C
    from moue.faptable import WrittenTable
    from moue.io.fapfile import write_fap
    from moue.io.timeline import timeline_csv, timeline_json
    kept = run(kb, EXAMPLES / "anger.apml")
    monkeypatch.setattr(C, "BLOCK", 7)
    lean = run(kb, EXAMPLES / "anger.apml", outputs_only=True)
    n = kept.table.n_frames
    assert isinstance(lean.table, WrittenTable) and n > 50
    assert [len(b) for b in lean.table.blocks] == [7] * (n // 7) + ([n % 7] if n % 7 else [])
    assert lean.table.used == kept.table.used and lean.table.n_frames == n
    assert lean.table.ints().dtype == np.int32 and np.array_equal(lean.table.ints(), kept.table.ints())
    assert np.array_equal(lean.table.rows, np.rint(kept.table.rows))
    assert write_fap(lean.table, 25.0, "a") == write_fap(kept.table, 25.0, "a")
    assert timeline_json(lean) == timeline_json(kept) and timeline_csv(lean) == timeline_csv(kept)


def test_the_range_check_in_blocks_names_the_frame_the_whole_check_names(kb_copy, monkeypatch):
    """Each block is checked before it is rounded; the first bad block names the first bad frame, as
    the check of the whole table does (the same message), and no table comes back."""
    import moue
    from moue.errors import MoueError
    from moue.face import compose as C
    face = kb_copy / "expressions/face.yaml"
    face.write_text(face.read_text().replace("faps: [open_jaw], gain: 11}", "faps: [open_jaw], gain: 400}"))
    kb = moue.load_kb(kb_copy)
    messages = []
    for block, lean in ((8192, False), (5, True), (8192, True)):
        monkeypatch.setattr(C, "BLOCK", block)
        with pytest.raises(MoueError) as err:
            run(kb, EXAMPLES / "anger.apml", outputs_only=lean)
        messages.append(str(err.value))
    assert "IN011 FAP 3 open_jaw reaches" in messages[0] and "at frame " in messages[0]
    assert messages[0].split("at frame ")[1].split()[0] != "0"
    assert messages == [messages[0]] * 3

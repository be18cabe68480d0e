"""Emotional lip shapes (paper §7, §7.1, §8.1, §9): tables, matrices, qualifiers, transitions, plots."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as hs

from conftest import EXAMPLES, ROOT
from moue.kb.model.base import PARAMS
from moue.lips.run import run_lips
from moue.lips.state import APEX
from moue.speech.builtin import text_to_utterance
from moue.speech.timing import read_timing
from test_animate import run_doc

P = {p: i for i, p in enumerate(PARAMS)}


def opening(st):
    return st.curves[:, P["ULH"]] + st.curves[:, P["LLH"]]


def test_mild_joy_is_table_1_exactly(kb):
    """LW of /b/ in /'aba/ under mild-joy = 0.2 N_aba + 0.8 J_aba (paper §7)."""
    utt = read_timing(kb, EXAMPLES / "aba.tsv", "it")
    st = run_lips(kb, utt, emotion="mild-joy")
    lk = kb.language("it")
    n = lk.visemes["neutral"].consonants["b"]["a"].LW.apex
    j = lk.visemes["joy"].consonants["b"]["a"].LW.apex
    b = next(i for i, p in enumerate(utt.phones) if p.base == "b")
    assert st.targets[b, 0, P["LW"], 0] == 0.2 * n + 0.8 * j
    assert st.targets[b, 1, P["LW"], 0] == 0.2 * n + 0.8 * j
    # and ULH comes from joy alone (its Table 1 column is 0 for neutral, 1 for joy)
    assert st.targets[b, 0, P["ULH"], 0] == lk.visemes["joy"].consonants["b"]["a"].ULH.apex


@pytest.mark.parametrize("word,emotion", [("aba", "joy"), ("mamma", "disgust")])
def test_paper_section_9_claims(kb, word, emotion):
    """Joy lowers the peak lip opening of /'aba/ (Fig. 8), disgust that of /mamma/ (Fig. 9); the
    generated curves start at the neutral position."""
    utt = read_timing(kb, EXAMPLES / f"{word}.tsv", "it")
    neutral = run_lips(kb, utt, fps=100)
    emo = run_lips(kb, utt, emotion=emotion, fps=100)
    assert opening(emo).max() < 0.9 * opening(neutral).max()
    assert np.all(neutral.curves[0] == 0) and np.all(emo.curves[0] == 0)
    # closures are kept: the bilabials still close under the emotion
    assert opening(emo).min() < 0 and opening(emo).min() == pytest.approx(opening(neutral).min(), abs=0.3)


def test_derived_tables_are_computed_and_written_alike(kb_copy, run):
    """Issue 32 item 1: the tables computed when the KB loads are the ones `--write` writes (parsed back,
    value for value, rounding included), for every language and emotion; writing twice gives the same
    bytes; without --write nothing is written and each table is said to be computed."""
    from moue.kb.load.derived import derived_document
    from moue.kb.load.yamlload import load_file
    r = run("kb", "derive-emotions", "--kb", kb_copy, "--lang", "en")
    assert r.code == 0 and r.out.splitlines()[0] == "visemes/en/joy.yaml: computed when the KB loads, by " \
        "rules/derive-emotions.yaml" and not (kb_copy / "visemes/en/joy.yaml").exists()
    for lang in ("it", "en", "cs", "de", "es", "ja"):
        out = kb_copy / "derived" / lang
        assert run("kb", "derive-emotions", "--kb", kb_copy, "--lang", lang, "-o", out, "--write").code == 0
        first = {p.name: p.read_bytes() for p in out.iterdir()}
        assert run("kb", "derive-emotions", "--kb", kb_copy, "--lang", lang, "-o", out, "--write").code == 0
        assert {p.name: p.read_bytes() for p in out.iterdir()} == first
        for emo in ("joy", "surprise", "fear", "anger", "disgust", "sadness"):
            written = load_file(out / f"{emo}.yaml", "t").data
            assert written == derived_document(kb_copy, lang, emo).data, (lang, emo)
        if lang != "it":
            m = kb_copy / "mapped" / lang
            assert run("kb", "map-visemes", "--kb", kb_copy, "--lang", lang, "-o", m, "--write").code == 0
            assert load_file(m / "neutral.yaml", "t").data == derived_document(kb_copy, lang, "neutral").data


def test_derived_values_follow_their_rules(kb):
    lk = kb.language("it")
    n, j = lk.visemes["neutral"], lk.visemes["joy"]
    assert j.provenance.kind == "derived"
    a = j.vowels["a1"]["pause"]
    assert a.ULH.apex == pytest.approx(n.vowels["a1"]["pause"].ULH.apex * 0.8) and a.ULH.rule == "joy.opening"
    assert a.LW.apex == pytest.approx(n.vowels["a1"]["pause"].LW.apex + 0.8) and a.LW.rule == "joy.corners"
    # closures (negative openings) are kept
    assert j.consonants["b"]["a"].ULH.apex == n.consonants["b"]["a"].ULH.apex < 0


def test_a_table_on_disk_takes_the_place_of_the_computed_one(kb_copy, run):
    """A measured or hand-edited table overrides the derivation (written by --write, then edited); deleting
    it brings the derivation back; an edit of the neutral table reaches every derived table."""
    from moue.kb.load import load_kb
    assert run("kb", "derive-emotions", "--kb", kb_copy, "--emotion", "joy", "--write").code == 0
    path = kb_copy / "visemes" / "it" / "joy.yaml"
    text = path.read_text().replace("kind: derived", "kind: measured", 1)
    assert "ULH: {apex: 5.7338," in text
    path.write_text(text.replace("ULH: {apex: 5.7338,", "ULH: {apex: 5.9,", 1))
    r = run("validate", kb_copy)
    assert r.code == 0 and "viseme tables on disk: visemes/it/joy.yaml (measured), visemes/it/neutral.yaml " \
        "(measured); computed when the KB loads: 5 mapped by viseme maps, 35 derived" in r.err
    assert load_kb(kb_copy).language("it").visemes["joy"].vowels["E1"]["S"].ULH.apex == 5.9
    path.unlink()
    derived = load_kb(kb_copy).language("it").visemes["joy"].vowels["E1"]["S"].ULH.apex
    assert derived == pytest.approx(5.7338)
    neutral = kb_copy / "visemes/it/neutral.yaml"
    n = neutral.read_text()
    line = next(x for x in n.splitlines() if x.startswith('  "E1":'))
    start = n.index(line)
    at = n.index("ULH: {apex: ", n.index('    "S":', start)) + len("ULH: {apex: ")
    end = n.index(",", at)
    neutral.write_text(n[:at] + str(float(n[at:end]) + 1.0) + n[end:])
    kb = load_kb(kb_copy)
    assert kb.language("it").visemes["joy"].vowels["E1"]["S"].ULH.apex != pytest.approx(derived)
    assert kb.language("en").visemes["neutral"] is not None


# -- qualifiers (paper §7.1) ----------------------------------------------------------------------------
def test_tension_strengthens_compression_and_stretching(kb):
    utt = read_timing(kb, EXAMPLES / "aba.tsv", "it")
    normal = run_lips(kb, utt, tension="normal")
    strong = run_lips(kb, utt, tension="strong")
    b = next(i for i, p in enumerate(utt.phones) if p.base == "b")
    assert strong.kp_v[b, APEX, P["LLH"]] == pytest.approx(1.3 * normal.kp_v[b, APEX, P["LLH"]])
    a = next(i for i, p in enumerate(utt.phones) if p.symbol == "a1")
    assert strong.kp_v[a, APEX, P["LW"]] == pytest.approx(1.2 * normal.kp_v[a, APEX, P["LW"]])
    assert strong.kp_v[a, APEX, P["JAW"]] == normal.kp_v[a, APEX, P["JAW"]]


def test_hypo_articulation_does_not_reach_the_apex(kb):
    utt = read_timing(kb, EXAMPLES / "aba.tsv", "it")
    medium = run_lips(kb, utt, articulation="medium")
    hypo = run_lips(kb, utt, articulation="hypo")
    assert opening(hypo).max() == pytest.approx(0.75 * opening(medium).max(), rel=0.02)


def test_fear_and_anger_default_to_strong_tension(kb):
    utt = read_timing(kb, EXAMPLES / "aba.tsv", "it")
    st = run_lips(kb, utt, emotion="anger")
    assert set(st.tension.tolist()) == {list(kb.qualifiers.tension).index("strong")}


def test_apml_tension_and_articulation_attributes(kb, tmp_path):
    _, utt, res = run_doc(kb, tmp_path, '<apml><theme tension="strong" articulation="hypo">la mamma</theme>'
                                        '<rheme>ama papà</rheme></apml>')
    st = res.lips
    first, last = utt.words[0].first_phone, utt.words[2].first_phone
    assert st.tension[first] == list(kb.qualifiers.tension).index("strong")
    assert st.articulation[first] == list(kb.qualifiers.articulation).index("hypo")
    assert st.tension[last] == list(kb.qualifiers.tension).index("normal")


def test_bad_qualifier_in_apml(run, tmp_path):
    p = tmp_path / "q.apml"
    p.write_text('<apml><theme tension="huge">ciao</theme></apml>')
    r = run("animate", p, "-o", tmp_path / "o.fap")
    assert r.code == 1 and r.err.strip() == (f'{p}:1:14: IN007 <theme tension="huge">: not one of strong, normal, '
                                             "light")


# -- transitions ------------------------------------------------------------------------------------------
def test_emotion_change_is_a_ramp_not_a_jump(kb, tmp_path):
    text = '<apml><theme>la mamma mostra il quadro</theme><rheme affect="joy">ama papà molto</rheme></apml>'
    doc, utt, res = run_doc(kb, tmp_path, text)
    from moue.face.expressions import instantiate
    from moue.lips.emotion_course import course
    from moue.lips.run import build_state
    mix = course(kb, utt, instantiate(kb, doc, utt, 25.0), "neutral", None, 25.0)
    joy = build_state(kb, utt, course=mix).emotion_weights["joy"][:, P["LW"]]   # what the run used
    first = utt.words[3].first_phone                    # 'ama': the rheme, where the smile starts
    top = int(np.flatnonzero(joy == 1)[0])              # the smile's apex
    assert joy[:first].max() == 0 and top > first
    rise, fall = joy[first - 1:top + 1], joy[top:]
    assert np.all(np.diff(rise) >= 0) and len(np.flatnonzero(np.diff(rise))) >= 2   # onset: monotone steps
    assert np.all(np.diff(fall) <= 0) and fall[-1] < 1                             # offset: it fades
    assert np.diff(rise).max() < 0.75
    # no jump in the lips beyond what articulation does anyway: compare with all-neutral and all-joy runs
    neutral = run_lips(kb, utt)
    joyful = run_lips(kb, utt, emotion="joy")
    for p in ("LW", "CR", "ULH"):
        i = P[p]
        step = np.abs(np.diff(res.lips.curves[:, i])).max()
        assert step <= max(np.abs(np.diff(neutral.curves[:, i])).max(), np.abs(np.diff(joyful.curves[:, i])).max()) + 1e-9


def test_the_targets_across_an_emotion_change_are_the_recorded_tables_mixed(kb, tmp_path):
    """Paper §7 across a change: each segment's targets are the sum over the recorded emotions of its
    per-parameter weights times that emotion's table read in its context (in the order of the tables),
    in the ramps (rows of their own) and outside them (rows of the emotion's blended table) alike;
    they stay rows (TableRows), bit for bit that sum."""
    from moue.face.expressions import instantiate
    from moue.lips.emotion_blend import matrix_v1
    from moue.lips.emotion_course import course
    from moue.lips.run import build_state
    from moue.lips.state import TableRows
    from moue.lips.targets import lookup_v1
    text = ('<apml><theme>la mamma mostra il quadro</theme><rheme affect="joy">ama papà molto</rheme>'
            '<theme affect="sadness">poi va via</theme></apml>')
    doc, utt, _ = run_doc(kb, tmp_path, text)
    mix = course(kb, utt, instantiate(kb, doc, utt, 25.0), "neutral", None, 25.0)
    st = build_state(kb, utt, course=mix)
    lookup_v1(st, {})
    per_table = {e: np.asarray(st.lookup(t)) for e, t in st.tables.items()}
    matrix_v1(st, {})
    assert isinstance(st.targets, TableRows) and st.steady is not None
    assert st.steady.any() and not st.steady.all() and len(st.emotion_names) >= 3
    want = np.zeros(st.targets.shape)
    for e, t in per_table.items():
        if e in st.emotion_weights:
            want = want + st.emotion_weights[e][:, None, :, None] * t
    assert np.array_equal(np.asarray(st.targets), want)


# -- command line ---------------------------------------------------------------------------------------
def test_curves_with_a_named_blend(run):
    neutral = run("curves", EXAMPLES / "aba.tsv").out
    blend = run("curves", EXAMPLES / "aba.tsv", "--emotion", "mild-joy")
    assert blend.code == 0 and blend.out != neutral


def test_plot_writes_png_and_svg(run, tmp_path):
    png, svg = tmp_path / "f.png", tmp_path / "f.svg"
    assert run("plot", EXAMPLES / "aba.tsv", "--emotions", "neutral,joy", "-o", png).code == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert run("plot", EXAMPLES / "mamma.tsv", "--emotions", "neutral,disgust", "-o", svg).code == 0
    assert "<svg" in svg.read_text()[:500]
    r = run("plot", EXAMPLES / "aba.tsv", "-o", tmp_path / "f.gif")
    assert r.code == 2 and "the plot is written as .png or .svg" in r.err
    r = run("plot", EXAMPLES / "aba.tsv", "--emotions", "neutral,jyo", "-o", png)
    assert r.code == 1 and "unknown emotion 'jyo'; did you mean 'joy'?" in r.err


def test_readme_figures_are_the_documented_command(run, tmp_path):
    readme = (ROOT / "README.md").read_text()
    for fig, word, emo in (("fig8_aba_joy", "aba", "joy"), ("fig9_mamma_disgust", "mamma", "disgust")):
        assert f"docs/{fig}.png" in readme
        assert f"moue plot examples/{word}.tsv --emotions neutral,{emo} -o docs/{fig}.png" in readme


# -- the temporal course, intensity and scope of the lips' emotion (issue 18) ----------------------------
def test_lip_emotion_follows_the_expressions_course(kb, tmp_path):
    """anger.apml: delay 40%, duration 40%, onset/offset 4 frames, intensity 1.5. The lips carry the
    anger with the face's timing: neutral before it (but for the anticipation of coarticulation, §8),
    the pure anger tables at 1.5 in the apex, where only apex segments shape the curve."""
    src = (EXAMPLES / "anger.apml").read_text()
    doc, utt, res = run_doc(kb, tmp_path, src)
    _, _, plain = run_doc(kb, tmp_path, src.replace(' affect="anger"', ""))
    _, _, whole = run_doc(kb, tmp_path, src.replace(' affect="anger"', ""), emotion="anger", intensity=1.5)
    inst = next(i for i in res.instances if i.emotion == "anger")
    assert (inst.start, inst.onset, inst.apex, inst.offset) == (21, 4, 6, 4)
    centres = 0.5 * (utt.starts + utt.ends) * 25
    first = int(np.flatnonzero(centres > inst.start)[0])          # the first segment the anger reaches
    before = int(np.floor(utt.phones[first - 2].start * 25))       # its consonant anticipates it (eq. 1)
    assert np.array_equal(res.lips.curves[:before], plain.lips.curves[:before])
    assert not np.array_equal(res.lips.curves[:inst.start + 2], plain.lips.curves[:inst.start + 2])
    apex = range(inst.start + inst.onset, inst.start + inst.onset + inst.apex)
    a, w, n = res.lips.curves[apex], whole.lips.curves[apex], plain.lips.curves[apex]
    same = np.all(np.abs(a - w) < 1e-9, axis=1)
    assert same.sum() >= 2                                    # where only apex segments shape the curve
    assert np.all(np.abs(a - w).max(axis=1) < np.abs(a - n).max(axis=1))   # the apex is anger's, at 1.5


def test_intensity_is_continuous_and_hits_the_blend_at_its_anchor(kb):
    from moue.lips.emotion_course import course, weights_at
    mild, half = weights_at(kb, "mild-joy", None), weights_at(kb, "joy", 0.5)
    assert set(mild) == set(half) and all(np.array_equal(mild[r], half[r]) for r in mild)     # Table 1 exactly
    utt = text_to_utterance(kb.language("it"), "la mamma mostra il quadro", "<t>")
    stressed = next(i for i, p in enumerate(utt.phones) if p.symbol == "a1")
    lw = []
    for x in (0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6):
        st = run_lips(kb, utt, course=course(kb, utt, None, "joy", x, 25.0))
        lw.append(st.kp_v[stressed, APEX, P["LW"]])
    assert np.all(np.diff(lw) > 0), lw                       # joy widens the lips, more with intensity
    neutral = run_lips(kb, utt).kp_v[stressed, APEX, P["LW"]]
    assert lw[0] > neutral


def test_joy_has_a_short_onset_and_labiodentals_follow_greta(kb):
    lib = kb.library.expressions
    assert lib["joy"].onset < min(lib["anger"].onset, lib["fear"].onset, lib["sadness"].onset)
    assert "paper §3" in lib["joy"].source
    for lang in ("it", "en", "cs"):
        degree = {}
        for g in kb.language(lang).consonant_groups.groups:
            for p in g.parameters:
                degree[(g.consonants.class_, p)] = g.degree
        assert degree[("labiodental", "ULH")] == "mild" and degree[("labiodental", "UP")] == "strong"
        assert degree[("labiodental", "CR")] == "strong"
        assert degree[("protruded", "JAW")] == "mild" and degree[("protruded", "LW")] == "strong"


def test_emotion_is_on_the_face_and_lip_emotion_on_the_lips(run, tmp_path):
    from moue.io.fapfile import read_fap
    both, lips = tmp_path / "e.fap", tmp_path / "l.fap"
    assert run("animate", "--text", "la mamma mostra il quadro", "--emotion", "joy", "-o", both).code == 0
    assert run("animate", "--text", "la mamma mostra il quadro", "--lip-emotion", "joy", "-o", lips).code == 0
    e, l = read_fap(both.read_text()), read_fap(lips.read_text())
    cheek = 41 - 1                                             # lift_l_cheek: AU6 of joy, not a lip FAP
    assert e.values[:, cheek].max() > 0 and l.values[:, cheek].max() == 0
    r = run("animate", "--text", "la mamma", "--emotion", "joy", "--lip-emotion", "joy", "-o", tmp_path / "x.fap")
    assert r.code == 2 and r.err == ("--lip-emotion: IN010 give --emotion (face and lips) or --lip-emotion (lips "
                                     "alone), not both\n") and not (tmp_path / "x.fap").exists()


def test_speech_rate_changes_the_timing_and_the_lips_together(run, tmp_path):
    """Paper §8.1 at 8, 12 and 16 phones/s: the utterance lasts in proportion, the lips open wider and
    press harder when slow, and still close at the bilabials when fast."""
    text = "la mamma mostra il quadro a papà"
    got = {}
    for rate in (8, 12, 16):
        tsv, csv = tmp_path / f"r{rate}.tsv", tmp_path / f"r{rate}.csv"
        assert run("phonemes", text, "--rate", str(rate), "-o", tsv).code == 0
        assert run("curves", tsv, "--rate", str(rate), "--fps", "400", "-o", csv).code == 0   # (fine sampling)
        utt = read_timing(load_kb_once(), tsv, "it")
        assert utt.speech_rate() == pytest.approx(rate, rel=1e-3)        # (times written to 0.1 ms)
        rows = np.loadtxt(csv, delimiter=",", skiprows=1)
        times, curves = rows[:, 0], rows[:, 1:]
        opening = curves[:, P["ULH"]] + curves[:, P["LLH"]]
        closed = []
        for p in utt.phones:
            if p.base in ("p", "m"):
                f = (times >= p.start) & (times < p.end)
                closed.append(opening[f].min())
        got[rate] = (utt.duration, opening.max(), min(closed), max(closed))
    d8, d12, d16 = (got[r][0] for r in (8, 12, 16))
    assert d8 / d12 == pytest.approx(12 / 8, rel=0.1) and d12 / d16 == pytest.approx(16 / 12, rel=0.1)
    # peak opening: slow = normal (both at or below the normal 14.1: the targets reached, not passed) > fast
    assert got[8][1] == pytest.approx(got[12][1], rel=0.01) and got[12][1] > got[16][1]
    assert got[8][2] <= got[12][2] <= got[16][2]               # compression (below 0): slow presses most
    assert got[16][3] <= 0                                     # every closure still reached when fast


def load_kb_once():
    from moue.kb.load import load_kb
    return load_kb()


def test_x_rate_slows_its_tag_and_its_lips(kb, tmp_path, run):
    """x-rate (a moue extension attribute, docs/apml.md): the tag's phones spoken at that rate, the rest
    as before; the lips of the slow part open wider and press harder (§8.1)."""
    from moue.apml.timing import apply_doc_rates
    slow = '<apml><theme>la mamma mostra il quadro</theme> <rheme x-rate="6">a papà</rheme></apml>'
    doc, utt, res = run_doc(kb, tmp_path, slow, trace=True)
    _, plain_utt, plain = run_doc(kb, tmp_path, slow.replace(' x-rate="6"', ""), trace=True)
    k = utt.words[5].first_phone                                   # 'a': the rheme
    assert [p.end for p in utt.phones[:k]] == [p.end for p in plain_utt.phones[:k]]
    part = [p for p in utt.phones[k:] if p.base != "pause"]
    assert len(part) / sum(p.end - p.start for p in part) == pytest.approx(6.0)
    m = next(i for i in range(k, len(utt.phones)) if utt.phones[i].base == "p")
    assert res.lips.kp_v[m, APEX, P["ULH"]] < plain.lips.kp_v[m, APEX, P["ULH"]] <= 0    # pressed harder
    theme = [p for p in utt.phones[:k] if p.base != "pause"]       # the theme keeps its own rate
    assert res.lips.rates[1] == pytest.approx(len(theme) / sum(p.end - p.start for p in theme))
    assert res.lips.rates[m] == 6.0
    assert apply_doc_rates(plain_utt, doc) is not plain_utt and apply_doc_rates(plain_utt, parse_apml_text(
        tmp_path, slow.replace(' x-rate="6"', ""))) is plain_utt
    bad = tmp_path / "b.apml"
    bad.write_text('<apml><rheme x-rate="fast">ciao</rheme></apml>')
    r = run("animate", bad, "-o", tmp_path / "b.fap")
    assert r.code == 1 and r.err == (f'{bad}:1:14: IN007 <rheme x-rate="fast">: must be a speech rate in phones per '
                                     "second, 2 to 40 (normal Italian: 14.1)\n")


def parse_apml_text(tmp_path, xml: str):
    from moue.apml.parse import parse_apml
    path = tmp_path / "p.apml"
    path.write_text(xml, encoding="utf-8")
    return parse_apml(path)


@given(hs.lists(hs.floats(allow_nan=False, allow_infinity=False) | hs.floats(-50, 50)
                | hs.integers(-10**7, 10**7).map(lambda i: i / 2**int(abs(i) % 24)), max_size=60))
def test_bulk_rounding_reads_back_what_the_written_table_says(values):
    """The derived tables round in bulk (numpy) to the numbers a parse of `moue kb derive-emotions
    --write`'s text gives: value for value, sign for sign, the same as Python's float(fmt(x))."""
    from moue.kb.tools.tablewriter import fmt, rounded
    want = [float(fmt(x)) for x in values]
    got = rounded(np.array(values, dtype=float)).tolist()
    assert [(w, math.copysign(1, w)) for w in want] == [(g, math.copysign(1, g)) for g in got]


def test_bulk_rounding_at_halfway_points_and_edges():
    from moue.kb.tools.tablewriter import fmt, rounded
    values = [0.0, -0.0, 1.234565, 1.2345650000001, 999999.5, 9999995.0, 0.15, 2.5e-5, 1e-20, 1e20, -3.0000005,
              123456.5, 0.1 + 0.2, 1.2 * 0.85]
    got = rounded(np.array(values + [float("nan"), float("inf")]))
    assert got[:-2].tolist() == [float(fmt(x)) for x in values]
    assert math.isnan(got[-2]) and got[-1] == float("inf")
    assert math.copysign(1, got[1]) == -1.0

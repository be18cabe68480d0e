"""Emotional lip shapes (paper §7, §7.1, §8.1, §9): tables, matrices, qualifiers, transitions, plots."""

from __future__ import annotations

import filecmp

import numpy as np
import pytest

from conftest import EXAMPLES, ROOT
from moue.kb.model.base import PARAMS
from moue.lips.run import run_lips
from moue.lips.state import APEX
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


def test_derived_tables_are_reproducible(kb_copy, run):
    out = kb_copy / "derived"
    assert run("kb", "derive-emotions", "--kb", kb_copy, "-o", out).code == 0
    for emo in ("joy", "surprise", "fear", "anger", "disgust", "sadness"):
        assert filecmp.cmp(out / f"{emo}.yaml", ROOT / "visemes" / "it" / f"{emo}.yaml", shallow=False), emo


def test_derived_values_follow_their_rules(kb):
    lk = kb.language("it")
    n, j = lk.visemes["neutral"], lk.visemes["joy"]
    assert j.provenance.kind == "derived"
    a = j.vowels["a1"]["pause"]
    assert a.ULH.apex == pytest.approx(n.vowels["a1"]["pause"].ULH.apex * 0.8) and a.ULH.rule == "joy.opening"
    assert a.LW.apex == pytest.approx(n.vowels["a1"]["pause"].LW.apex + 0.8) and a.LW.rule == "joy.corners"
    # closures (negative openings) are kept
    assert j.consonants["b"]["a"].ULH.apex == n.consonants["b"]["a"].ULH.apex < 0


def test_a_measured_table_is_used_unchanged(kb_copy, run):
    path = kb_copy / "visemes" / "it" / "joy.yaml"
    text = path.read_text().replace("kind: derived", "kind: measured", 1)
    path.write_text(text.replace("ULH: {apex: 5.7338,", "ULH: {apex: 5.9,", 1))
    assert run("validate", kb_copy).code == 0
    from moue.kb.load import load_kb
    assert load_kb(kb_copy).language("it").visemes["joy"].vowels["E1"]["S"].ULH.apex == 5.9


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
    from moue.animate import lip_controls
    from moue.lips.run import build_state
    emotions, _, _ = lip_controls(kb, utt, doc, "neutral")
    joy = build_state(kb, utt, emotions=emotions).emotion_weights["joy"][:, P["LW"]]   # what the run used
    changes = np.flatnonzero(np.diff(joy) != 0)
    last = utt.words[-1].first_phone
    assert joy[0] == 0 and joy[last] == 1
    rise = joy[: last + 1]
    assert len(changes) >= 2 and np.all(np.diff(rise) >= -1e-12)          # several small monotone steps
    assert np.diff(rise).max() < 0.6
    # no jump in the lips beyond what articulation does anyway: compare with all-neutral and all-joy runs
    neutral = run_lips(kb, utt)
    joyful = run_lips(kb, utt, emotion="joy")
    for p in ("LW", "CR", "ULH"):
        i = P[p]
        step = np.abs(np.diff(res.lips.curves[:, i])).max()
        assert step <= max(np.abs(np.diff(neutral.curves[:, i])).max(), np.abs(np.diff(joyful.curves[:, i])).max()) + 1e-9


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

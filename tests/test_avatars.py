"""Avatar formats (issue 16): ARKit blendshapes, Live Link Face CSV, TalkingHead, Oculus visemes, Rhubarb,
Moho, Polly; mapped by expressions/targets/ and checked on real utterances."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import EXAMPLES, ROOT
from moue.pipeline import animate
from moue.kb.model.names import PARAMS
from moue.speech.builtin import text_to_utterance
from moue.targets.export import avatar, dense_ints, render
from moue.targets.names import ARKIT, LIVELINK, LIVELINK_ROTATIONS

GOLDEN = ROOT / "tests" / "golden"
FORMATS = [("livelink", ".csv"), ("arkit", ".json"), ("talkinghead", ".json"), ("oculus", ".json"),
           ("rhubarb", ".json"), ("rhubarb", ".tsv"), ("rhubarb", ".xml"), ("moho", ".dat"), ("polly", ".jsonl")]
EMOTIONS = ("neutral", "joy", "surprise", "fear", "anger", "disgust", "sadness")
UTTERANCES = {"it": ["la mamma porta una bella pipa", "ufo, idee e vino buono"],
              "en": ["the baby bought a bubble", "two cheese moods, please"]}


def moue(*args):
    p = subprocess.run([sys.executable, "-m", "moue", *map(str, args)], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


@pytest.mark.parametrize("fmt,ext", FORMATS)
def test_golden_files_of_the_example(tmp_path, fmt, ext):
    out = tmp_path / f"anger.{fmt}{ext}"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", out, "--format", fmt)[0] == 0
    golden = GOLDEN / out.name
    if os.environ.get("MOUE_REGEN_GOLDEN"):
        golden.parent.mkdir(exist_ok=True)
        golden.write_bytes(out.read_bytes())
    assert out.read_bytes() == golden.read_bytes(), f"regenerate with MOUE_REGEN_GOLDEN=1 if intended: {golden}"


def test_livelink_layout(tmp_path):
    out = tmp_path / "a.csv"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", out, "--format", "livelink")[0] == 0
    lines = out.read_text().splitlines()
    head = lines[0].split(",")
    assert head == ["Timecode", "BlendShapeCount", *LIVELINK, *LIVELINK_ROTATIONS] and len(head) == 63
    assert len(lines) == 1 + 62
    for k, line in enumerate(lines[1:]):
        cells = line.split(",")
        assert len(cells) == 63 and cells[1] == "61"
        assert re.fullmatch(r"\d\d:\d\d:\d\d:\d\d\.\d\d\d", cells[0])
        assert cells[0] == f"00:00:{k // 25:02d}:{k % 25:02d}.000"
        assert all(0 <= float(x) <= 1 for x in cells[2:54])


def _runs(kb, tmp):
    """Each utterance under each emotion, as an APML affect (face and lips)."""
    import shutil
    from moue.apml.parse import parse_apml
    for lang, texts in UTTERANCES.items():
        lk = kb.language(lang)
        if lk.speech is None and not shutil.which("festival"):
            continue                      # English is timed by Festival (.ci/run installs it)
        for text in texts:
            if lk.speech is None:
                from moue.speech.festival import festival_utterance
                utt = festival_utterance(lk, text, "<t>", None)
            else:
                utt = text_to_utterance(lk, text, "<t>")
            for emotion in EMOTIONS:
                path = tmp / f"{lang}-{emotion}.apml"
                affect = "" if emotion == "neutral" else f' affect="{emotion}"'
                path.write_text(f"<apml><rheme{affect}>{text}</rheme></apml>")
                doc = parse_apml(path)
                res = animate(kb, utt, doc, fps=25)
                yield lang, text, emotion, utt, res, avatar(kb, dense_ints(res.table), 25.0, utt)


@pytest.fixture(scope="module")
def runs(kb, tmp_path_factory):
    return list(_runs(kb, tmp_path_factory.mktemp("apml")))


def test_jaw_open_follows_jaw(runs):
    # while speaking (an expression's own jaw, e.g. surprise's drop, shows in the pauses, as it should)
    for lang, text, emotion, utt, res, a in runs:
        t = np.arange(len(a.weights)) / 25
        speech = np.zeros(len(t), bool)
        for p in utt.phones:
            if p.base != "pause":
                speech |= (t >= p.start) & (t < p.end)
        jaw_open = a.weights[speech, ARKIT.index("jawOpen")]
        face_jaw = res.table.row(3)[speech]                     # the face's jaw: lips + the expression's share
        assert np.corrcoef(jaw_open, face_jaw)[0, 1] >= 0.95, (lang, text, emotion)
        if any(3 in i.values for i in res.instances):
            continue            # surprise drops the jaw itself (AU26/27): jawOpen shows it, beyond the lips' JAW
        r = np.corrcoef(jaw_open, res.lips.curves[speech, PARAMS.index("JAW")])[0, 1]
        assert r >= 0.9, (lang, text, emotion, r)


def test_bilabials_close_and_show_pp(runs):
    for lang, text, emotion, utt, res, a in runs:
        opening = res.lips.curves[:, 0] + res.lips.curves[:, 1]
        for p in utt.phones:
            if p.base not in ("p", "b", "m"):
                continue
            f0, f1 = int(np.floor(p.start * 25)), int(np.ceil(p.end * 25)) + 1
            f = f0 + int(np.argmin(opening[f0:f1]))
            w = {k: a.weights[f, ARKIT.index(k)] for k in ("mouthClose", "mouthPressLeft", "jawOpen",
                                                           "mouthLowerDownLeft", "mouthUpperUpLeft", "mouthFunnel")}
            # closed in ARKit's terms: pressed, or the jaw's opening held shut by mouthClose, or the rest
            # pose (lips touching are the neutral face: issue 31, no press at rest)
            at_rest = max(w["mouthLowerDownLeft"], w["mouthUpperUpLeft"], w["mouthFunnel"]) < 0.1
            closed = (w["mouthPressLeft"] >= 0.5 or w["mouthClose"] >= 0.5
                      or (at_rest and w["jawOpen"] <= w["mouthClose"] + 0.05))
            assert closed, (lang, text, emotion, p, w)
            cue = next(c for c in a.cues if c.start <= (p.start + p.end) / 2 < c.end)
            assert (cue.viseme, cue.shape) == ("PP", "A"), (lang, text, emotion, p, cue)


def test_u_puckers_more_than_i(runs):
    for lang, text, emotion, utt, res, a in runs:
        if lang != "it" or not text.startswith("ufo"):
            continue
        mid = {p.symbol: int(round((p.start + p.end) / 2 * 25)) for p in utt.phones}
        pucker = a.weights[:, ARKIT.index("mouthPucker")]
        assert pucker[mid["u1"]] > pucker[mid["i"]] + 0.3, emotion


def test_joy_raises_the_smile(runs):
    by = {(lang, text, emotion): a for lang, text, emotion, _, _, a in runs}
    for lang, texts in UTTERANCES.items():
        for text in texts:
            joy, neutral = by[(lang, text, "joy")], by[(lang, text, "neutral")]
            k = ARKIT.index("mouthSmileLeft")
            assert joy.weights[:, k].mean() > neutral.weights[:, k].mean() + 0.05


def test_values_cues_and_times_are_well_formed(runs):
    for lang, text, emotion, utt, res, a in runs:
        assert a.weights.min() >= 0 and a.weights.max() <= 1
        assert np.allclose(a.visemes.sum(axis=1), 1)
        assert a.cues[0].start == 0 and a.cues[-1].end == pytest.approx(a.duration)
        for c, d in zip(a.cues, a.cues[1:]):
            assert c.end == d.start and c.end > c.start                       # contiguous
        th = json.loads(render(a, "talkinghead", Path("x.json")))
        assert th["vtimes"] == sorted(th["vtimes"]) and all(d > 0 for d in th["vdurations"])
        assert set(th["visemes"]) <= {"aa", "E", "I", "O", "U", "PP", "SS", "TH", "CH", "FF", "kk", "nn", "RR",
                                      "DD", "sil"}
        marks = [json.loads(x) for x in render(a, "polly", Path("x.jsonl")).splitlines()]
        assert [m["time"] for m in marks] == sorted(m["time"] for m in marks)
        for m in marks:
            if m["type"] == "word":
                assert text.encode()[m["start"]:m["end"]].decode() == m["value"]


def test_min_hold_stops_chatter(kb):
    from moue.targets import compute as C
    utt = text_to_utterance(kb.language("it"), "la gatta strilla e scappa sul tetto di stra", "<t>")
    res = animate(kb, utt, None, fps=25)
    src = C.Sources(kb, dense_ints(res.table))
    raw = C.phone_cues(kb, utt, src, 25.0)
    held = C.hold(raw, 0.08, {"PP", "FF"})
    assert len(held) < len(raw)
    assert all(c.end - c.start >= 0.08 - 1e-9 or c.viseme in ("PP", "FF") for c in held[:-1])


def test_round_trip_fap_livelink_gives_the_same_cues(tmp_path):
    fap = tmp_path / "a.fap"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", fap)[0] == 0
    direct, csv, back = tmp_path / "d.json", tmp_path / "a.csv", tmp_path / "b.json"
    assert moue("convert", fap, "-o", direct, "--format", "rhubarb")[0] == 0
    assert moue("convert", fap, "-o", csv)[0] == 0
    assert moue("convert", csv, "-o", back, "--format", "rhubarb")[0] == 0
    assert json.loads(direct.read_text())["mouthCues"] == json.loads(back.read_text())["mouthCues"]
    cues = json.loads(direct.read_text())["mouthCues"]
    assert "A" in {c["value"] for c in cues} and len(cues) > 5


def test_bad_formats_and_extensions(tmp_path):
    out = tmp_path / "x.json"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", out, "--format", "rhubarbb") == (
        2, "", "--format: IN010 unknown format 'rhubarbb'; the formats are fap, json, csv, livelink, arkit, "
        "talkinghead, oculus, rhubarb, moho, polly; did you mean 'rhubarb'?\n")
    dat = tmp_path / "x.dat"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", dat, "--format", "rhubarb") == (
        2, "", f"{dat}: IN010 the extension '.dat' contradicts --format rhubarb (which writes .json, .tsv, "
        ".xml)\n")
    assert not out.exists() and not dat.exists()


def test_a_mapping_naming_an_unknown_blendshape_is_located(kb_copy):
    ark = kb_copy / "expressions/targets/arkit.yaml"
    ark.write_text(ark.read_text().replace("  jawForward:", "  jawFrwd:"))
    cues = kb_copy / "expressions/targets/cues.yaml"
    cues.write_text(cues.read_text().replace("  nn: H\n", "  nn: Q\n"))
    code, out, _ = moue("validate", kb_copy)
    lines = [line for line in out.splitlines() if "KB032" in line]
    ln = next(i for i, t in enumerate(ark.read_text().splitlines(), 1) if t.startswith("  jawFrwd:"))
    cl = next(i for i, t in enumerate(cues.read_text().splitlines(), 1) if t == "  nn: Q")
    assert code == 1 and lines == [
        f"{kb_copy}/expressions/targets/arkit.yaml:{ln}:3: KB032 unknown ARKit blendshape 'jawFrwd'; did you mean "
        "'jawForward'?",
        f"{kb_copy}/expressions/targets/cues.yaml:{cl}:7: KB032 unknown Rhubarb shape 'Q'"]


def test_explain_names_the_mapping_entry():
    code, out, _ = moue("explain", EXAMPLES / "anger.apml", "--at", "1.9", "--control", "mouthSmileLeft")
    ark = (ROOT / "expressions/targets/arkit.yaml").read_text().splitlines()
    line = next(i for i, t in enumerate(ark, 1) if "id: arkit.smile_l," in t)
    lines = out.splitlines()
    assert code == 0 and lines[0] == "frame 48 at 1.9200 s: mouthSmileLeft = 0.6767 (clamped to 0..1)"
    assert lines[1].startswith("  arkit.smile_l: 0.0067 x (raise_l_cornerlip_o ")
    assert lines[1].endswith(f"@ expressions/targets/arkit.yaml:{line}")
    assert lines[2].startswith("  mouth cue: E / Rhubarb C") and "by languages.it.E" in lines[2]


# -- issue 31: what an avatar user sees --------------------------------------------------------------------

def _vowels_in_closed_cues(kb, speech: str) -> tuple[int, int]:
    from moue.apml.parse import parse_apml
    from moue.apml.timing import apply_doc_pauses
    from moue.pipeline import animate
    from moue.speech.builtin import text_to_utterance
    from moue.targets.export import avatar
    from moue.targets.compute import OCULUS
    lk = kb.language("it")
    doc = parse_apml(EXAMPLES / "anger.apml")
    if speech == "festival":
        from moue.speech.festival import festival_utterance
        utt = festival_utterance(lk, doc.text)
    else:
        utt = text_to_utterance(lk, doc.text, "x")
    utt, _ = apply_doc_pauses(utt, doc, lk)
    res = animate(kb, utt, doc)
    cues = avatar(kb, None, 25.0, res.utt, "", table=res.table).cues
    lost = total = 0
    for p in res.utt.phones:
        if p.base == "pause" or lk.manifest.phonemes[p.base].type != "vowel":
            continue
        frames = np.arange(np.ceil(p.start * 25 - 1e-9), np.ceil(p.end * 25 - 1e-9)) / 25
        if not len(frames):
            continue                              # a vowel between two frames: no frame can show it
        total += 1
        for t in frames:                          # every frame of the vowel shows an open cue
            k = min(int(np.searchsorted(cues.end, t, side="right")), len(cues.end) - 1)
            if OCULUS[cues.viseme[k]] in ("sil", "PP"):
                lost += 1
                break
    return lost, total


@pytest.mark.parametrize("speech", ["builtin", "festival"])
def test_cue_formats_keep_every_vowel_open(kb, speech):
    """The hold merges consonants only (cues.yaml protected): no vowel of at least one frame falls inside
    a closed cue (before: 1 of 10 with built-in timing, 4 of 10 with Festival's, "bello" one PP)."""
    if speech == "festival" and shutil.which("festival") is None:
        pytest.skip("needs Festival (.ci/run installs it)")
    lost, total = _vowels_in_closed_cues(kb, speech)
    assert total == 10 and lost == 0


def test_talkinghead_moves_the_mouth_by_one_track_on_time(tmp_path):
    out = tmp_path / "a.json"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", out, "--format", "talkinghead")[0] == 0
    d = json.loads(out.read_text())
    assert d["visemes"] == [] and d["vtimes"] == [] and "jawOpen" in d["anim"]["vs"]     # the blendshapes
    dt = d["anim"]["dt"]
    assert dt[0] == 0 and set(dt[1:]) == {40.0} and len(dt) == 62       # frame k at k x 40 ms, not (k + 1)
    assert len(d["anim"]["vs"]["jawOpen"]) == 62


def test_talkinghead_visemes_track_leaves_the_mouth_blendshapes_out(kb_copy, tmp_path):
    cues = kb_copy / "expressions/targets/cues.yaml"
    cues.write_text(cues.read_text().replace("talkinghead_mouth: blendshapes", "talkinghead_mouth: visemes"))
    out = tmp_path / "a.json"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", out, "--format", "talkinghead", "--kb", kb_copy)[0] == 0
    d = json.loads(out.read_text())
    assert d["visemes"] and not [k for k in d["anim"]["vs"] if k.startswith(("jaw", "mouth", "tongue"))]
    assert "browDownLeft" in d["anim"]["vs"]                    # the rest of the face still moves


def test_a_neutral_silent_face_is_arkit_neutral(tmp_path):
    tsv = tmp_path / "s.tsv"
    tsv.write_text("#\t0.0\t1.0\n")
    out = tmp_path / "s.json"
    assert moue("animate", "--timing", tsv, "--style", "none", "-o", out, "--format", "arkit")[0] == 0
    w = np.array(json.loads(out.read_text())["weights"])
    assert w.shape[0] == 26 and np.abs(w).max() <= 0.01       # no press, no close: the rest pose

"""APML, the expression model (paper §3-5), composition, `moue animate`, writers and hostile input."""

from __future__ import annotations

import json
import time

import jsonschema
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as hs
from hypothesis.extra import numpy as hnp

from conftest import EXAMPLES, ROOT
from moue.pipeline import animate
from moue.apml.parse import parse_apml
from moue.apml.timing import apply_doc_pauses, tag_time
from moue.errors import MoueError
from moue.face.expressions import timing
from moue.faptable import FapTable
from moue.io.fapfile import read_fap, write_fap
from moue.kb.model.base import PARAMS
from moue.speech.builtin import text_to_utterance

ANGER = ('<apml><performative type="inform"><theme belief-relation="gen-spec" affect="anger" delay="40%" '
         'duration="40%" onset="4" offset="4" intensity="1.5">la mamma mostra il quadro nuovo</theme>'
         '</performative></apml>')


def run_doc(kb, tmp_path, xml: str, **kw):
    """A document animated with the tags' expressions alone (no agent style: these are the paper's
    expression model; tests/test_behaviour.py checks the behaviours)."""
    kw.setdefault("style", "none")
    path = tmp_path / "doc.apml"
    path.write_text(xml, encoding="utf-8")
    doc = parse_apml(path)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, str(path)), doc, lk)
    return doc, utt, animate(kb, utt, doc, **kw)


# -- temporal course (paper §5) -------------------------------------------------------------------
def test_paper_example_frame_exact(kb, tmp_path):
    doc, utt, res = run_doc(kb, tmp_path, ANGER)
    tag = next(t for t in doc.tags if t.name == "theme")
    t0, t1 = tag_time(utt, tag.char_start, tag.char_end)
    T = t1 - t0
    (inst,) = [i for i in res.instances if i.meaning == "anger"]
    start = int(np.floor((t0 + 0.4 * T) * 25 + 0.5))
    total = int(np.floor(0.4 * T * 25 + 0.5))
    assert (inst.start, inst.onset, inst.offset, inst.apex) == (start, 4, 4, total - 8)
    assert inst.intensity == 1.5
    # FAP 31 (raise_l_i_eyebrow) is moved by AU4 only: 0.8 x -195 FAPU x intensity 1.5 at the apex
    full = 0.8 * -195 * 1.5
    brow = res.values[:, 30]
    assert brow[start] == 0 and brow[start - 1] == 0
    assert brow[start + 2] == pytest.approx(full / 2)
    assert np.allclose(brow[start + 4: start + 4 + inst.apex + 1], full)
    assert brow[start + total - 2] == pytest.approx(full / 2)
    assert brow[start + total] == 0 and brow[start + total + 1] == 0


def test_timing_rules_by_hand(kb):
    lib = kb.library
    anger = lib.expressions["anger"]
    # the paper's attributes over a 2.0 s tag starting at 0.4 s, 25 fps
    assert timing(2.0, 0.4, anger, lib, {"delay": 0.4, "duration": 0.4, "onset": 4, "offset": 4}, 25) == (30, 4, 12, 4)
    # defaults: start at the tag, length T, library onset 0.4 s = 10 frames, offset 0.5 s = 13 frames (half up)
    assert timing(2.0, 0.4, anger, lib, {}, 25) == (10, 10, 27, 13)
    # duration changes only the apex
    assert timing(2.0, 0.4, anger, lib, {"duration": 0.5}, 25) == (10, 10, 2, 13)
    # too short: onset and offset shrink in proportion, apex 0
    assert timing(0.4, 0.0, anger, lib, {}, 25) == (0, 4, 0, 6)
    # onset 0 means the default constant
    assert timing(2.0, 0.4, anger, lib, {"onset": 0}, 25) == (10, 10, 27, 13)


def test_joy_onset_shorter_sadness_offset_longer(kb):
    lib = kb.library
    assert timing(3, 0, lib.expressions["joy"], lib, {}, 25)[1] < timing(3, 0, lib.expressions["sadness"], lib, {}, 25)[1]
    assert timing(3, 0, lib.expressions["sadness"], lib, {}, 25)[3] > timing(3, 0, lib.expressions["joy"], lib, {}, 25)[3]


# -- intensity and visibility (paper §4) ----------------------------------------------------------
def _regions(kb, res):
    brows = [n for n in range(31, 39) if np.any(res.values[:, n - 1] != 0)]
    eyes = [n for n in range(19, 31) if np.any(res.values[:, n - 1] != 0)]
    return brows, eyes


def test_mild_fear_shows_only_around_the_mouth(kb, tmp_path):
    _, _, mild = run_doc(kb, tmp_path, '<apml><rheme affect="fear" intensity="0.4">la mamma mostra</rheme></apml>')
    _, _, extreme = run_doc(kb, tmp_path, '<apml><rheme affect="fear" intensity="1.2">la mamma mostra</rheme></apml>')
    assert _regions(kb, mild) == ([], [])
    brows, eyes = _regions(kb, extreme)
    assert brows and eyes
    # mouth corners: stretched in both (AU20), more at the higher intensity
    assert 0 < np.abs(mild.values[:, 52]).max() < np.abs(extreme.values[:, 52]).max()


def test_intensity_multiplies_every_fap(kb, tmp_path):
    _, _, one = run_doc(kb, tmp_path, '<apml><theme affect="surprise">la mamma</theme></apml>')
    _, _, more = run_doc(kb, tmp_path, '<apml><theme affect="surprise" intensity="1.5">la mamma</theme></apml>')
    assert np.allclose(more.values[:, 30], 1.5 * one.values[:, 30])


# -- composition -----------------------------------------------------------------------------------
def test_bilabial_inside_a_strong_smile_still_closes(kb, tmp_path):
    _, utt, res = run_doc(kb, tmp_path, '<apml><rheme affect="joy" intensity="2">la mamma ama papà</rheme></apml>')
    ulh, llh = PARAMS.index("ULH"), PARAMS.index("LLH")
    lips = res.lips
    checked = 0
    for p in utt.phones:
        if p.base in ("m", "p", "b"):
            frames = np.flatnonzero((lips.frames >= p.start) & (lips.frames < p.end))
            if len(frames):
                # lips own the vertical lip FAPs there: the output equals the lip model, closed
                assert np.allclose(res.values[frames, 3], lips.faps[frames, 3])
                assert np.allclose(res.values[frames, 4], lips.faps[frames, 4])
                assert (lips.curves[frames, ulh] + lips.curves[frames, llh]).min() <= 0
                checked += 1
    assert checked >= 4
    # the smile shows in the corners meanwhile
    assert res.values[:, 11].max() > 100


def test_affect_sets_the_lip_emotion(kb, tmp_path):
    _, utt, res = run_doc(kb, tmp_path, '<apml><theme>la mamma</theme> <rheme affect="joy">ama papà</rheme></apml>')
    st = res.lips
    emotion = [st.emotion_names[k] for k in st.emotion_of]
    # the smile (onset 0.2 s) takes over the lips within the rheme's first word
    assert emotion[utt.words[0].first_phone] == "neutral" and emotion[utt.words[2].last_phone] == "joy"
    assert st.emotion_weights is None           # an end-to-end run frees the lip intermediates (lean)


def test_pause_inserts_silence(kb, tmp_path):
    _, utt, _ = run_doc(kb, tmp_path, '<apml><theme>la mamma<pause sec="1.5"/> mostra</theme></apml>')
    pauses = [p for p in utt.phones if p.base == "pause"]
    assert any(abs((p.end - p.start) - 1.5) < 1e-9 for p in pauses)


# -- writers ----------------------------------------------------------------------------------------
def test_fap_file_round_trip(run, tmp_path):
    out = tmp_path / "x.fap"
    assert run("animate", EXAMPLES / "anger.apml", "-o", out).code == 0
    text = out.read_text()
    header = [l for l in text.splitlines() if not l.startswith("#")][0].split()
    stream = read_fap(text)
    assert header[0] == "2.1" and float(header[2]) == 25 and int(header[3]) == len(stream.values)
    used = sorted(np.flatnonzero(stream.mask[0]) + 1)
    again = write_fap(FapTable.from_dense(stream.values.astype(float), used), 25, stream.name)
    assert read_fap(again.decode("ascii")).values.tolist() == stream.values.tolist()
    assert again.decode("ascii").splitlines()[1:] == text.splitlines()[1:]


def test_fap_reader_accepts_greta_files():
    mask = "0 0 1 1 1 1 1 1 1 1 1 1 1 0 0 1 1 " + "0 " * 23 + "1 1 " + "0 " * 8 + "1 " * 13 + "0 0 0 0 0 0"
    assert len(mask.split()) == 69
    data = "0 73 -43 -362 52 52 -43 -43 -362 -362 0 0 -3 -6 36 36 -34 -120 52 52 -34 -34 -120 -120 0 0 2 2 0"
    s = read_fap(f"# a comment\n2.1 AU_Interpolation_2.fap 25 1\n{mask}\n{data}\n")
    assert s.values[0, 2] == 73 and s.values[0, 3] == -43 and s.values[0, 62] == 0 and s.mask[0].sum() == 28
    one = "0 " * 68
    s = read_fap("2.1 w 25 1\n" + "1" + one[1:] + "\n0 0\n")      # Greta: FAP 1 with a single value
    assert s.values[0, 0] == 0


@pytest.mark.parametrize("case", ["moue", "greta-wide", "greta-single", "floats", "masks-vary", "comment-inside",
                                  "trailing-blank", "extra-lines", "tabs", "huge"])
def test_the_fast_fap_reader_reads_as_the_general_one(case, monkeypatch):
    """A file with one mask for every frame and integer values is read by numpy (an hour: 14 s -> under
    1 s); its values and masks are those of the line-by-line path, and anything else goes to that path."""
    from moue.io import fapfile
    rng = np.random.default_rng(len(case))
    bits = np.zeros(68, int)
    bits[rng.choice(np.arange(2, 68), 12, replace=False)] = 1
    if case.startswith("greta"):
        bits[0] = bits[1] = 1
    width = {"greta-wide": 4 + 6 + 12, "greta-single": 2 + 12}.get(case, 12)
    frames = []
    for f in range(40):
        vals = rng.integers(-900, 900, width)
        line = " ".join(map(str, [f, *vals]))
        mask = " ".join(map(str, bits)) + (" 0" if case.startswith("greta") else "")
        if case == "floats" and f == 7:
            line += ".0"
        if case == "masks-vary" and f == 3:
            mask = mask[:-1] + ("1" if mask[-1] == "0" else "0")
            line += " 5"
        if case == "tabs" and f == 5:
            line = line.replace(" ", "\t", 1)
        if case == "huge" and f == 9:
            line = line.rsplit(" ", 1)[0] + " 2000000"
        frames.append(f"{mask}\n{line}\n")
        if case == "comment-inside" and f == 20:
            frames.append("# halfway\n")
    text = "# moue FAP stream\n2.1 x 25 40\n" + "".join(frames) + ("\n\n" if case == "trailing-blank" else "")
    if case == "extra-lines":
        text += frames[0]
    regular = case in ("moue", "greta-wide", "greta-single", "trailing-blank")
    assert (fapfile._read_regular(text) is not None) == regular
    try:
        fast = read_fap(text)
    except MoueError as exc:
        fast = exc.problems[0].render()
    monkeypatch.setattr(fapfile, "_read_regular", lambda text: None)
    try:
        general = read_fap(text)
    except MoueError as exc:
        general = exc.problems[0].render()
    if isinstance(general, str):
        assert fast == general and case == "huge"
    else:
        assert (fast.name, fast.fps) == (general.name, general.fps)
        assert np.array_equal(fast.values, general.values) and np.array_equal(fast.mask, general.mask)


def test_json_timeline_matches_its_schema(run, tmp_path):
    out = tmp_path / "x.json"
    assert run("animate", EXAMPLES / "anger.apml", "-o", out).code == 0
    doc = json.loads(out.read_text())
    schema = json.loads((ROOT / "schemas" / "timeline.schema.json").read_text())
    jsonschema.validate(doc, schema)
    assert doc["frames"] == len(doc["values"]) and len(doc["values"][0]) == len(doc["faps"])
    tags = {e["meaning"] for e in doc["expressions"] if "." not in e["tag"]}
    assert tags == {"anger", "eyebrows_raise", "joy", "emphasis"}          # eyebrows_raise: gen-spec
    assert {e["tag"].split(".")[0] for e in doc["expressions"] if "." in e["tag"]} <= {"blink", "gaze", "head"}


def test_csv_and_format_from_extension(run, tmp_path):
    out = tmp_path / "x.csv"
    assert run("animate", "--text", "la mamma", "-o", out).code == 0
    lines = out.read_text().splitlines()
    assert lines[0].startswith("frame,time,open_jaw,lower_t_midlip,")
    r = run("animate", "--text", "la mamma", "-o", tmp_path / "x.bin")
    assert r.code == 2 and "cannot tell the format from '.bin'" in r.err


def test_timing_only_gives_lips_and_neutral_face(run, tmp_path):
    out = tmp_path / "x.json"
    assert run("animate", "--timing", EXAMPLES / "mamma.tsv", "-o", out, "--style", "none").code == 0
    doc = json.loads(out.read_text())
    assert doc["expressions"] == [] and max(doc["faps"]) <= 60
    # with the agent's style, the face around the lips behaves: only eye and head FAPs are added
    assert run("animate", "--timing", EXAMPLES / "mamma.tsv", "-o", out, "--seed", "1").code == 0
    styled = json.loads(out.read_text())
    assert set(styled["faps"]) - set(doc["faps"]) <= set(range(19, 27)) | {48, 49, 50}
    assert all(e["tag"].startswith(("blink.", "gaze.", "head.")) for e in styled["expressions"])


def test_output_is_deterministic(run, tmp_path):
    (tmp_path / "1").mkdir()
    (tmp_path / "2").mkdir()
    for d in ("1", "2"):
        for ext in ("fap", "json", "csv"):
            assert run("animate", EXAMPLES / "anger.apml", "-o", tmp_path / d / f"x.{ext}").code == 0
    for ext in ("fap", "json", "csv"):
        assert (tmp_path / "1" / f"x.{ext}").read_bytes() == (tmp_path / "2" / f"x.{ext}").read_bytes()


# -- bad and hostile input ---------------------------------------------------------------------------
BAD = [
    ('<apml><theme delay="140%">ciao</theme></apml>',
     'doc.apml:1:14: IN007 <theme delay="140%">: a delay is a percentage of the tag\'s speech time, 0% to 100%'),
    ('<apml><theme onset="-3">ciao</theme></apml>',
     'doc.apml:1:14: IN007 <theme onset="-3">: must be a whole number of animation frames >= 0 (0 = the default constant)'),
    ('<apml><theme intensity="abc">ciao</theme></apml>',
     'doc.apml:1:14: IN007 <theme intensity="abc">: must be a number between 0 and 10 (1 = the library\'s expression)'),
    ('<apml><them>ciao</them></apml>', "doc.apml:1:7: IN006 unknown tag <them>; did you mean 'theme'?"),
    ('<apml>\n<theme afect="joy">ciao</theme></apml>',
     "doc.apml:2:8: IN007 <theme> has no attribute 'afect'; did you mean 'affect'?"),
    ('<apml><theme affect="jy">ciao</theme></apml>',
     'doc.apml:1:14: IN007 <theme affect="jy">: no such expression in the library; did you mean \'joy\'?'),
    ('<apml><performative type="shout">ciao</performative></apml>',
     'doc.apml:1:21: IN007 <performative type="shout">: not one of greet, question, inform, paraphrase, suggest, '
     'implore, order, propose, warn, approve, praise, recognize, disagree, agree, criticize, accept, advice, confirm, '
     'incite, refuse, ask, request, announce, beg'),
    ('<apml><theme>ciao</theme>', "doc.apml:1:26: IN006 malformed XML: Premature end of data in tag apml line 1"),
    ('<apml><pause sec="x"/>ciao</apml>',
     'doc.apml:1:14: IN007 <pause sec="x">: sec must be a number of seconds between 0 and 60'),
]


@pytest.mark.parametrize("xml,expected", BAD, ids=[b[1].split(" ", 2)[1] + str(i) for i, b in enumerate(BAD)])
def test_bad_apml_is_located_and_writes_nothing(xml, expected, run, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "doc.apml").write_text(xml)
    (tmp_path / "keep.fap").write_text("previous output\n")
    r = run("animate", "doc.apml", "-o", "keep.fap")
    assert r.code == 1 and r.err.strip() == expected
    assert (tmp_path / "keep.fap").read_text() == "previous output\n"
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".keep")] == []


HOSTILE = {
    "xxe_file": '<?xml version="1.0"?><!DOCTYPE apml [<!ENTITY x SYSTEM "file://SECRET">]><apml><theme>&x;</theme></apml>',
    "xxe_url": '<?xml version="1.0"?><!DOCTYPE apml [<!ENTITY x SYSTEM "http://127.0.0.1:9/x">]><apml>&x;</apml>',
    "billion_laughs": ('<?xml version="1.0"?><!DOCTYPE apml [<!ENTITY a "ha"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">'
                       '<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;">]><apml>&d;</apml>'),
    "external_dtd": '<?xml version="1.0"?><!DOCTYPE apml SYSTEM "http://127.0.0.1:9/apml.dtd"><apml><theme>ciao</theme></apml>',
    "deep": "<apml>" + "<theme>" * 100_000 + "ciao" + "</theme>" * 100_000 + "</apml>",
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_hostile_apml_is_refused_quickly(name, run, tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET-CONTENT")
    path = tmp_path / f"{name}.apml"
    path.write_text(HOSTILE[name].replace("SECRET", str(secret)))
    out = tmp_path / "out.fap"
    t0 = time.perf_counter()
    r = run("animate", path, "-o", out)
    elapsed = time.perf_counter() - t0
    assert elapsed < 1.0
    if name == "external_dtd":      # the DOCTYPE is ignored, never fetched: a normal document
        assert r.code == 0
        return
    assert r.code == 1 and "IN006" in r.err and not out.exists()
    assert "TOP-SECRET-CONTENT" not in r.err + r.out


def test_huge_document_is_refused_before_reading(run, tmp_path):
    path = tmp_path / "huge.apml"
    with open(path, "wb") as fh:
        fh.write(b"<apml><theme>")
        fh.seek(100 * 2**20)
        fh.write(b"</theme></apml>")
    t0 = time.perf_counter()
    r = run("animate", path, "-o", tmp_path / "o.fap")
    assert time.perf_counter() - t0 < 1.0
    assert r.code == 1 and r.err.strip() == f"{path}: IN006 document is 100 MB; moue reads APML documents up to 8 MB"


def test_hostile_errors_are_refusals(tmp_path):
    p = tmp_path / "x.apml"
    p.write_text(HOSTILE["billion_laughs"])
    with pytest.raises(MoueError) as exc:
        parse_apml(p)
    assert "not allowed" in exc.value.problems[0].message or "amplification" in exc.value.problems[0].message


def test_shipped_apml_dtd_accepts_the_examples():
    from lxml import etree
    dtd = etree.DTD(str(ROOT / "schemas" / "apml.dtd"))
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False)
    for doc in ("anger.apml", "hello.apml"):
        tree = etree.parse(str(EXAMPLES / doc), parser)
        assert dtd.validate(tree), dtd.error_log
    bad = etree.fromstring('<apml><theme delay="x" tension="huge">x</theme></apml>', parser)
    assert not dtd.validate(bad)


@given(hnp.arrays(np.int64, hnp.array_shapes(min_dims=2, max_dims=2, min_side=1, max_side=12),
                  elements=hs.one_of(hs.integers(-300, 300), hs.integers(-999_999, 9_999_999))))
def test_fast_integer_formatting_equals_plain_python(values):
    """Both paths: narrow ranges go through a table, wide ones (frame numbers of long documents:
    100,000 frames is 67 min at 25 fps) are encoded directly."""
    from moue.io.fastfmt import int_rows
    plain = "".join(" ".join(map(str, row)) + "\n" for row in values.tolist()).encode()
    assert int_rows(values) == plain
    assert int_rows(values, prefix=b"M\n") == b"".join(b"M\n" + line + b"\n" for line in plain.splitlines())
    assert int_rows(values, ",").decode() == plain.decode().replace(" ", ",")
    assert int_rows(values.T.copy().T) == plain                    # any memory layout
    assert int_rows(values + 0.25) == plain                        # floats are rounded (half to even)
    numbered = "".join(f"{i} " * bool(values.shape[1]) + " ".join(map(str, row)) + "\n"
                       for i, row in enumerate(values.tolist())).replace(" \n", "\n").encode()
    assert int_rows(values, index=True) == numbered


@given(hnp.arrays(np.int64, hnp.array_shapes(min_dims=2, max_dims=2, min_side=0, max_side=9),
                  elements=hs.integers(-999_999, 9_999_999)))
def test_the_json_values_are_json_dumps_of_the_rows(values):
    """The timeline's values are written by the integer writer, as json.dumps writes the lists."""
    from moue.io.timeline import _values_blocks
    assert "".join(_values_blocks(values)) == json.dumps(values.tolist(), separators=(",", ":"))
    cut = len(values) // 2                     # and as the row blocks of a WrittenTable, one may be empty
    parts = [values[:cut], values[cut:cut], values[cut:]]
    assert "".join(_values_blocks(parts)) == json.dumps(values.tolist(), separators=(",", ":"))


def test_the_csv_timeline_in_blocks_is_a_row_per_frame(monkeypatch):
    """The CSV is written CHUNK rows at a time: frame, time (4 decimals), the values as written; the
    frame numbers and times run on across blocks."""
    from types import SimpleNamespace

    from moue.faptable import FapTable, WrittenTable
    from moue.io import fastfmt
    from moue.io.timeline import timeline_csv, timeline_csv_blocks
    monkeypatch.setattr(fastfmt, "CHUNK", 4)
    rng = np.random.default_rng(3)
    rows = rng.integers(-500, 500, (2, 11)) + rng.choice([0.0, 0.5, -0.5], (2, 11))
    table = FapTable([3, 48], rows)
    want = ("frame,time,open_jaw,head_pitch\n-,s,MNS,AU\n"
            + "".join(f"{f},{f / 25.0:.4f},{round(a)},{round(b)}\n" for f, (a, b) in enumerate(rows.T.tolist())))
    result = SimpleNamespace(table=table, used=table.used, fps=25.0)
    assert timeline_csv(result) == want and len(list(timeline_csv_blocks(result))) == 1 + 3
    ints = np.rint(rows.T).astype(np.int32)
    written = WrittenTable(table.used, [ints[:5], ints[5:]], 11)
    assert timeline_csv(SimpleNamespace(table=written, used=written.used, fps=25.0)) == want


@pytest.mark.parametrize("chunk", [1, 3, 7, 50])
def test_fast_integer_formatting_across_blocks(monkeypatch, chunk):
    """Rows are formatted CHUNK at a time and the prefix goes in after the padding is dropped (each
    newline becomes newline + prefix, a block's trailing prefix starting the next block): every block
    size gives the plain text, .5 values round half to even as Python's round does."""
    from moue.io import fastfmt
    monkeypatch.setattr(fastfmt, "CHUNK", chunk)
    rng = np.random.default_rng(7)
    values = rng.integers(-700, 700, (23, 5)) + rng.choice([0.0, 0.5, -0.5, 0.49], (23, 5))
    rounded = [[round(x) for x in row] for row in values.tolist()]
    mask = b"0 1 1\n"
    plain = "".join(f"{i} " + " ".join(map(str, row)) + "\n" for i, row in enumerate(rounded)).encode()
    blocks = list(fastfmt.int_row_blocks(values, " ", mask, index=True))
    assert b"".join(blocks) == b"".join(mask + line + b"\n" for line in plain.splitlines())
    assert len(blocks) == 1 + -(-23 // chunk)                     # the prefix, then one per block
    assert fastfmt.int_rows(values, ",") == "".join(",".join(map(str, row)) + "\n" for row in rounded).encode()
    assert fastfmt.int_rows(values[:, :0], prefix=mask) == (mask + b"\n") * 23     # prefix, empty line
    # a list of row blocks (a WrittenTable's), cut anywhere, one empty, reads as the whole table
    parts = [values[:4], values[4:4], values[4:15], values[15:]]
    assert b"".join(fastfmt.int_row_blocks(parts, " ", mask, index=True)) == b"".join(blocks)
    assert fastfmt.int_rows([values[:1], values[1:]], ",") == fastfmt.int_rows(values, ",")
    assert fastfmt.int_rows([np.zeros((0, 5)), np.zeros((0, 5))]) == b""


def test_fast_integer_formatting_refuses_what_it_cannot_write():
    from moue.io.fastfmt import int_rows
    for bad in (10_000_000, -1_000_000):
        with pytest.raises(ValueError, match="values beyond -999999..9999999"):
            int_rows(np.array([[0, bad]]))


def test_out_of_range_faps_are_an_error_not_an_animation(kb_copy, run, tmp_path):
    face = kb_copy / "expressions/face.yaml"
    face.write_text(face.read_text().replace("faps: [open_jaw], gain: 11}", "faps: [open_jaw], gain: 1100}"))
    out = tmp_path / "x.fap"
    r = run("animate", "--kb", kb_copy, "--text", "la mamma", "-o", out)
    assert r.code == 1 and "IN011 FAP 3 open_jaw reaches" in r.err and "beyond the +-4096 FAPU" in r.err
    assert not out.exists()


def test_preview_sheet_and_gif(run, tmp_path):
    fap = tmp_path / "a.fap"
    assert run("animate", EXAMPLES / "anger.apml", "-o", fap).code == 0
    sheet, gif = tmp_path / "s.png", tmp_path / "a.gif"
    assert run("preview", fap, "-o", sheet).code == 0
    assert sheet.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert run("preview", fap, "-o", gif, "--every", "2").code == 0
    from PIL import Image
    frames = read_fap(fap.read_text()).values.shape[0]
    with Image.open(gif) as im:
        assert im.n_frames == (frames + 1) // 2
    r = run("preview", fap, "-o", tmp_path / "x.mp4")
    assert r.code == 2 and "written as .png, .svg or .gif" in r.err


def test_preview_geometry_follows_the_faps():
    from moue.player.geometry import geometry
    v = np.zeros((2, 68))
    v[1, 2] = 400          # open_jaw
    v[1, 30] = 300         # raise_l_i_eyebrow
    v[1, 11] = 200         # raise_l_cornerlip
    geo = geometry(v)
    assert geo.shapes["head"][1, 12, 1] < geo.shapes["head"][0, 12, 1]             # the chin goes down
    assert geo.shapes["left brow"][1, :, 1].max() > geo.shapes["left brow"][0, :, 1].max()
    left_corner = geo.shapes["mouth"][:, geo.shapes["mouth"].shape[1] // 2 - 1]     # x > 0: the face's left
    assert left_corner[0, 0] > 0 and left_corner[1, 1] > left_corner[0, 1]         # ... goes up


def test_explain_a_fap_of_an_apml_document(run):
    r = run("explain", EXAMPLES / "anger.apml", "--at", "1.0", "--fap", "raise_l_i_eyebrow")
    assert r.code == 0
    lines = r.out.splitlines()
    assert lines[0] == "frame 25 at 1.0000 s: FAP 31 raise_l_i_eyebrow = -234.0 FAPU (written -234)"
    assert "anger (<theme> line 4, intensity 1.5): envelope 1.00 x -234.0 = -234.0 FAPU" in r.out
    assert "@ expressions/library.yaml:" in r.out and "composition: policy 'add'" in r.out
    r = run("explain", EXAMPLES / "anger.apml", "--at", "0.48", "--fap", "4", "--param", "ULH")
    assert "composition: policy 'speech' = lips + (1 - s) x expression" in r.out and "speaking s = 1.00" in r.out
    r2 = run("explain", EXAMPLES / "anger.apml", "--at", "1.12", "--fap", "raise_l_m_eyebrow")
    assert ("region 'brows' @ expressions/face.yaml:" in r2.out and "affect x 1.00 (anger, envelope 1.00); "
            "belief-relation x 0.00 (eyebrows_raise, envelope 1.00)" in r2.out)
    # at 0.48 s the anger (delay 40%) has not started: the lips are neutral; at 1.0 s it is at its apex
    assert "ULH = " in r.out and "'m' in context 'a' @ visemes/it/neutral.yaml:" in r.out
    r = run("explain", EXAMPLES / "anger.apml", "--at", "1.0", "--param", "ULH")
    assert "emotion_blend: weights neutral -0.50, anger 1.50 @ rules/emotions.yaml:" in r.out
    assert ("1.00 x anger@1.5: <theme> " in r.out and "affect anger, intensity 1.5, apex (envelope 1.00)" in r.out)
    r = run("explain", EXAMPLES / "anger.apml", "--at", "1", "--fap", "open_jwa")
    assert r.code == 1 and "unknown FAP 'open_jwa'; did you mean 'open_jaw'?" in r.err


@given(hs.lists(hs.tuples(hs.integers(0, 40), hs.integers(0, 4), hs.integers(0, 6), hs.integers(0, 4),
                          hs.sampled_from([0, 1, 2]), hs.sampled_from([0.5, 1.0])), max_size=8),
       hs.sampled_from(["max", "add", "last"]))
def test_render_equals_instance_by_instance_composition(specs, policy):
    """render's envelope tracks give what composing instance by instance gives (paper §3: overlapping
    expressions combine by the declared policy)."""
    from moue.face.expressions import Instance, render
    library = [{31: 100.0, 32: -40.0}, {31: -80.0, 53: 20.0}, {4: 7.5}]
    shared = {}
    insts = []
    for k, (start, on, apex, off, which, inten) in enumerate(specs):
        vals = shared.setdefault((which, inten), {n: v * inten for n, v in library[which].items()})
        insts.append(Instance(f"m{which}", "theme", 1, start, on, apex, off, inten, vals, None, k % 3))
    n = 50
    ref = np.zeros((n, 68))
    used = set()
    order = sorted(insts, key=lambda i: (i.depth, i.start)) if policy == "last" else insts
    for inst in order:
        env = inst.envelope()[: max(0, n - inst.start)]
        if not len(env):
            continue
        used |= set(inst.values)
        for num, v in inst.values.items():
            cur = ref[inst.start:inst.start + len(env), num - 1]
            block = v * env
            if policy == "add":
                cur += block
            elif policy == "last":
                cur[env > 0] = block[env > 0]
            else:
                cur[np.abs(block) > np.abs(cur)] = block[np.abs(block) > np.abs(cur)]
    from moue.face import expressions
    saved = expressions.BLOCK, expressions.FEW
    try:
        for block in (0, 10**9):                 # FAP by FAP (long documents) and as blocks (short)
            for few in (0, 10**9):               # envelopes all at once, and one by one
                expressions.BLOCK, expressions.FEW = block, few
                table = render(insts, n, policy)
                assert table.used == sorted(used)
                assert np.allclose(table.dense(), ref, atol=1e-9)
    finally:
        expressions.BLOCK, expressions.FEW = saved


def test_head_rotations_are_checked_in_angle_units(tmp_path):
    """Greta's head action units reach 60,000 AU (0.6 rad): <performative type="suggest"> (AU55 0.6, a head
    tilt) animates, its head roll within the quarter turn, not refused by the FAPU bound of the lips."""
    src = tmp_path / "s.apml"
    src.write_text('<apml><performative type="suggest">Prova questo.</performative></apml>')
    from moue import api
    anim = api.animate(src, style="none")
    roll = anim.result.table.row(50)
    assert roll.min() == pytest.approx(-0.6 * 60000) and abs(roll).max() < 157_080


def test_render_keeps_a_track_to_its_own_frames():
    """An hour's gaze shifts each have values of their own (one group each): a track over the whole
    timeline for each (527 groups, 386 MB for an hour, found by bench/pipeline.py) must not come back.
    400 short instances of distinct values on 20,000 frames: whole-timeline tracks would need 64 MB."""
    import tracemalloc

    from moue.face.expressions import Instance, render
    insts = [Instance("look", "gaze", 1, 50 * k, 3, 10, 3, 1.0, {23: float(k + 1), 25: -float(k)}, None, 0)
             for k in range(400)]
    tracemalloc.start()
    table = render(insts, 20_000, "max")
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 8_000_000                       # the output's two rows are 0.3 MB
    assert table.used == [23, 25]
    row = table.rows[0]
    assert row[50 * 7 + 4] == 8.0 and row[50 * 7 + 20] == 0.0      # look 7 at its apex, then gone

"""The second attack campaign (issue 29), by class: each class has a generated family of variants, so a
variant of a fixed input fails too. The short form runs in the suite; MOUE_SOAK=1 runs thousands
(hypothesis' soak profile, see conftest.py), each case bounded in time.

Classes here: data never becomes markup in the page (SEC1, SEC3); a KB value that reaches another program
is a plain name (SEC2); a KB names files only inside itself (SEC4); an option that names a file names no
path (SEC5); nothing of a file that is not a style is quoted (SEC7); a workspace is taken only from a
folder that is safe (discovery).
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import unicodedata
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st
from lxml import html as lhtml

from conftest import EXAMPLES



def moue(*args, cwd=None, env=None, timeout=120):
    p = subprocess.run([sys.executable, "-m", "moue", *map(str, args)], capture_output=True, text=True, cwd=cwd,
                       timeout=timeout, env=env)
    return p.returncode, p.stdout, p.stderr


# -- the family of hostile strings: markup, placeholders, quotes, every Unicode category -------------------

PAYLOADS = [
    "<img src=x onerror=document.title='PWNED'>@@DATA@@",
    "@@TITLE@@@@AUDIO@@@@DATA@@@@CSP@@",
    "</script><script>document.title='PWNED'</script>",
    "<!--<script>",
    "]]><svg onload=document.title='PWNED'>",
    "\" onmouseover=\"document.title='PWNED'",
    "&lt;b&gt; &amp; &#x3c;",
    "\u2028\u2029 line separators",
    "\\u003c/script\\u003e",
]
# one character of each Unicode general category (controls included), in and around markup
_CATEGORIES = {}
for _cp in range(0x20000):
    _CATEGORIES.setdefault(unicodedata.category(chr(_cp)), chr(_cp))
CATEGORY_CHARS = "".join(c for k, c in sorted(_CATEGORIES.items()) if k not in ("Cs",))
hostile = st.one_of(st.sampled_from(PAYLOADS),
                    st.lists(st.sampled_from(PAYLOADS + list(CATEGORY_CHARS) + ["<", ">", "&", "@@", "</", "<!--"]),
                             min_size=1, max_size=12).map("".join),
                    st.text(min_size=1, max_size=40))


def _page_of(title: str, word: str) -> str:
    import numpy as np

    from moue.player.page import page_data, render_page
    values = np.zeros((3, 68))
    tiers = {"words": [[0.0, 0.04, word]], "tags": [[0.0, 0.08, word]]}
    data, blob = page_data(values, 25.0, title=title, tiers=tiers, faps={}, curves={})
    return "".join(render_page(data, blob, None)), data


def _check_page(text: str, data: dict, title: str) -> None:
    doc = lhtml.document_fromstring(text)
    scripts = doc.findall(".//script")
    assert [s.get("id") for s in scripts] == ["blob", "data", None]   # the frames, the data, the page's script
    assert json.loads(scripts[1].text) == json.loads(json.dumps(data))     # the data come back exactly, as data
    h1 = doc.get_element_by_id("title")
    assert len(h1) == 0 and len(doc.find(".//title")) == 0              # text only, no element inside
    if title.isascii() and title.isprintable():
        assert h1.text_content() == title
    for el in doc.iter():
        if not isinstance(el.tag, str):
            continue
        assert not [a for a in el.attrib if a.lower().startswith("on")], el.tag       # no handler attribute
    assert doc.find(".//img") is None and doc.find(".//svg") is None
    csp = doc.find(".//meta[@http-equiv='Content-Security-Policy']").get("content")
    assert "unsafe-inline" not in csp.split("script-src", 1)[1].split(";", 1)[0]


@pytest.mark.parametrize("payload", PAYLOADS)
def test_sec1_sec3_page_payloads_stay_data(payload):
    text, data = _page_of(payload + ".fap", payload)
    _check_page(text, data, payload + ".fap")


@given(title=hostile, word=hostile)
def test_sec1_sec3_any_title_and_word_stay_data(title, word):
    text, data = _page_of(title, word)
    _check_page(text, data, title)


def test_sec1_the_page_script_runs_by_its_hash():
    import base64
    import hashlib
    import re
    text, _ = _page_of("x", "y")
    script = re.search(r"<script>(.*?)</script>", text, re.S).group(1)
    digest = base64.b64encode(hashlib.sha256(script.encode()).digest()).decode()
    assert f"script-src 'sha256-{digest}';" in text


def test_sec1_sec3_chromium_runs_no_payload_from_a_name_an_attribute_or_a_word(tmp_path, browser):
    """The real pages of hostile names: .apml, .fap and .json inputs, an APML attribute and a timeline word."""
    name = "<img src=x onerror=document.title='PWNED'>@@DATA@@"
    apml = tmp_path / f"{name}.apml"
    apml.write_text('<apml><performative type="inform"><deictic obj="&lt;!--&lt;script&gt;">'
                    '<rheme affect="anger">la mamma</rheme></deictic></performative></apml>', encoding="utf-8")
    fap = tmp_path / f"{name}.fap"
    assert moue("animate", apml, "-o", fap, "-q")[0] == 0
    timeline = tmp_path / f"{name}.json"
    assert moue("animate", apml, "-o", timeline, "-q")[0] == 0
    data = json.loads(timeline.read_text())
    for w in data.get("words", []):
        w["text"] = "<!--<script>"
    timeline.write_text(json.dumps(data))
    for src in (apml, fap, timeline):
        page = tmp_path / (src.suffix[1:] + ".html")
        code, _, err = moue("view", src, "-o", page, "-q")
        assert code == 0, err
        browser.open(page.as_uri())
        assert browser.evaluate("document.title") == f"{src.name} — moue view"
        assert browser.evaluate("document.getElementById('title').textContent") == src.name
        assert browser.evaluate("document.querySelectorAll('img,svg').length") == 0
        assert browser.evaluate("__moue.frame") == 0 and browser.evaluate("__moue.ready") is True


# -- SEC2: every KB value that reaches another program ---------------------------------------------------

INJECTIONS = ['voice_lp_diphone) (system "id > f") (voice_lp_diphone', "x;touch f", "$(touch f)", "`touch f`",
              "../../../tmp/evil", "/etc/passwd", "a b", "x\n(system \"id\")", "", "voice\u00e9", "x\"y", "-rf",
              "it --path=/tmp", "x" * 80]
REACHING = {("festival", "voice"): "voice_lp_diphone", ("festival", "encoding"): "latin-1",
            ("festival", "packages", 0): "festival", ("espeak", "voice"): "it", ("espeak", "packages", 0): "espeak-ng"}


def _manifest_with(kb, where: tuple, value):
    import copy
    data = copy.deepcopy(kb.docs["rules/it/language.yaml"].data)
    node = data
    for k in where[:-1]:
        node = node.setdefault(k, []) if k == "packages" else node[k]
    if isinstance(node, list) and not node:
        node.append(value)
    else:
        node[where[-1]] = value
    return data


@pytest.mark.parametrize("where", list(REACHING), ids=lambda w: ".".join(map(str, w)))
@pytest.mark.parametrize("value", INJECTIONS, ids=range(len(INJECTIONS)))
def test_sec2_values_reaching_other_programs_are_refused(kb, where, value):
    from pydantic import ValidationError

    from moue.kb.model.lang import Language
    data = _manifest_with(kb, where, value)
    with pytest.raises(ValidationError) as exc:
        Language.model_validate(data)
    assert [e["loc"][:len(where)] for e in exc.value.errors()] == [where]


@pytest.mark.parametrize("where", list(REACHING), ids=lambda w: ".".join(map(str, w)))
def test_sec2_the_shipped_values_pass(kb, where):
    from moue.kb.model.lang import Language
    Language.model_validate(_manifest_with(kb, where, REACHING[where]))


def test_sec2_a_scheme_voice_is_a_located_error_and_festival_never_runs_it(kb_copy, tmp_path):
    man = kb_copy / "rules/it/language.yaml"
    man.write_text(man.read_text().replace("voice: voice_lp_diphone",
                                           'voice: voice_lp_diphone) (system "id > f") (voice_lp_diphone'))
    code, out, _ = moue("validate", kb_copy)
    assert code == 1 and out.startswith(f"{kb_copy}/rules/it/language.yaml:72:10: KB012 festival.voice: a Festival "
                                        "voice is the name of its Scheme function (letters, digits and _), e.g. "
                                        "voice_lp_diphone, got 'voice_lp_diphone) (system \"id > f\"...'\n")
    for kb_args, cwd in ((["--kb", kb_copy], tmp_path), ([], kb_copy)):
        (kb_copy / "moue.yaml").write_text("format: 1\nlanguages: [it]\ndefault_language: it\n")
        code, _, err = moue("animate", EXAMPLES / "anger.apml", *kb_args, "--speech", "festival", "-o",
                            tmp_path / "x.fap", cwd=cwd)
        assert code == 1 and "KB012 festival.voice" in err
        assert not (cwd / "f").exists() and not (tmp_path / "x.fap").exists()


def test_sec2_a_value_that_skipped_validation_is_checked_before_the_call(kb):
    from moue.errors import MoueError
    from moue.speech.festival import festival_utterance
    lk = kb.language("it")
    fest = lk.manifest.festival.replace(voice="x) (system \"id\")")      # (Records skip validation)
    bad = type("LK", (), {"manifest": lk.manifest.replace(festival=fest),
                          "manifest_path": lk.manifest_path, "id": "it"})()
    with pytest.raises(MoueError) as exc:
        festival_utterance(bad, "ciao")
    assert exc.value.problems[0].render().startswith("rules/it/language.yaml: KB012 festival.voice: a Festival voice")


# -- SEC4: a KB names files only inside itself -----------------------------------------------------------

@pytest.mark.parametrize("value,inside", [("lexicon.tsv", True), ("../../visemes/it/neutral.yaml", True),
                                          ("../it/lexicon.tsv", True), ("../../../x.tsv", False),
                                          ("/etc/passwd", False), ("a/../../../../x", False),
                                          ("../../rules/../../x", False), ("link/x.tsv", False)])
def test_sec4_kb_file_resolves_inside_the_root(tmp_path, value, inside):
    from moue.kb.load.kbase import kb_file
    root = tmp_path / "kb"
    (root / "rules" / "it").mkdir(parents=True)
    (root / "rules" / "it" / "link").symlink_to(tmp_path)            # a symlink out of the KB
    got = kb_file(root, root / "rules" / "it", value)
    assert (got is not None) == inside


@pytest.mark.parametrize("role,value", [("lexicon", "/etc/passwd"), ("lexicon", "../../../x.tsv"),
                                        ("speech", "../../../../etc/hostname"),
                                        ("neutral", "../../../other/visemes/it/neutral.yaml")])
def test_sec4_validate_refuses_a_file_outside_and_reads_none_of_it(kb_copy, role, value):
    man = kb_copy / "rules/it/language.yaml"
    text = man.read_text()
    key = {"lexicon": "  lexicon: lexicon.tsv", "speech": "  speech: speech.yaml",
           "neutral": "    neutral: ../../visemes/it/neutral.yaml"}[role]
    assert key in text
    man.write_text(text.replace(key, key.split(":")[0] + ": " + value))
    line = text[:text.index(key)].count("\n") + 1
    code, out, _ = moue("validate", kb_copy)
    where = "files.visemes.neutral" if role == "neutral" else f"files.{role}"
    assert code == 1 and out == (f"{kb_copy}/rules/it/language.yaml:{line}:{len(key.split(':')[0]) + 3}: KB003 "
                                 f"{where} '{value}' is outside the knowledge base folder; a KB file names only "
                                 "files inside its own KB\n")


# -- SEC5: an option that names a file inside -o names no path -------------------------------------------

@pytest.mark.parametrize("emotion", ["../../evil", "/tmp/evil", "neutral/../../x", "rage", "", "joy\n"])
def test_sec5_import_greta_emotion_is_a_recorded_emotion(tmp_path, emotion):
    lipdata = tmp_path / "in" / "LipData.xml"
    lipdata.parent.mkdir()
    lipdata.write_text('<lipdata>\n<vowel name="a">\n<target name="ULO" apex="1" middle="1" apextime="0.5"/>'
                       '\n</vowel>\n</lipdata>\n')
    (tmp_path / "run").mkdir()
    code, _, err = moue("kb", "import-greta", lipdata, "-o", tmp_path / "run" / "out", "--emotion", emotion,
                        cwd=tmp_path / "run")
    assert code == 2 and err.startswith(f"--emotion: IN010 unknown emotion {emotion!r}; a viseme table is one of "
                                        "neutral, joy, surprise, fear, anger, disgust, sadness")
    assert [p.name for p in tmp_path.rglob("*")] == ["in", "run", "LipData.xml"] or \
        sorted(p.name for p in tmp_path.rglob("*")) == ["LipData.xml", "in", "run"]


# -- SEC7: nothing of a file that is not a style is quoted ------------------------------------------------

SECRET = "root:x:0:0:the secret line that must not be printed"


@pytest.mark.parametrize("body", [SECRET + "\n", f"{SECRET}: 1\n", f"- {SECRET}\n", f"k: {SECRET}\n", "12\n",
                                  f"'{SECRET}'\n", f"{{a: [{SECRET}]}}\n"])
def test_sec7_a_file_that_is_not_a_style_is_not_quoted(tmp_path, body):
    secret = tmp_path / "secret.txt"
    secret.write_text(body)
    link = tmp_path / "style.yaml"
    link.symlink_to(secret)
    code, out, err = moue("animate", EXAMPLES / "anger.apml", "--style", link, "-o", tmp_path / "x.fap")
    assert code == 2 and out == ""
    assert err == (f"{link}: KB012 not an agent style: a style is a mapping with the keys blink, description, "
                   "gaze, head, provenance, sources (docs/apml.md, Behaviours)\n")


# -- discovery: a workspace only from a safe folder, and always named --------------------------------------

WS = "format: 1\nlanguages: [it]\ndefault_language: it\n"


@pytest.mark.parametrize("mode,why", [(0o1777, "can be written by every user"), (0o777, "can be written by every user"),
                                      (0o755, None)])
def test_discovery_skips_a_workspace_others_can_write(kb_copy, tmp_path, mode, why):
    shared = tmp_path / "shared"
    shutil_copy = __import__("shutil").copytree
    shutil_copy(kb_copy, shared)
    (shared / "moue.yaml").write_text(WS)
    (shared / "work").mkdir()
    shared.chmod(mode)
    env = {**os.environ}
    env.pop("MOUE_KB", None)
    code, _, err = moue("animate", "--text", "ciao", "-o", tmp_path / "x.fap", cwd=shared / "work", env=env)
    shared.chmod(0o755)
    assert code == 0
    summary = err.splitlines()[-1]
    if why:
        assert err.splitlines()[0] == (f"moue: ignoring the workspace {shared}/moue.yaml: the folder {shared} {why}; "
                                       f"give --kb {shared} to use it anyway, or --kb shipped for the shipped "
                                       "knowledge base")
        assert "knowledge base:" not in summary
    else:
        assert len(err.splitlines()) == 1 and summary.endswith(f"; knowledge base: the workspace {shared} (moue.yaml)")


def test_discovery_skips_a_workspace_of_another_user(kb_copy, tmp_path):
    if os.geteuid() != 0:
        pytest.skip("needs root to give a folder to another user")
    other = tmp_path / "other"
    __import__("shutil").copytree(kb_copy, other)
    (other / "moue.yaml").write_text(WS)
    os.chown(other / "moue.yaml", 65534, 65534)
    env = {k: v for k, v in os.environ.items() if k != "MOUE_KB"}
    code, _, err = moue("animate", "--text", "ciao", "-o", tmp_path / "x.fap", cwd=other, env=env)
    assert code == 0 and f"the file {other}/moue.yaml belongs to another user" in err.splitlines()[0]


@pytest.mark.parametrize("how", [["--kb", "shipped"], "MOUE_KB=", "MOUE_KB=shipped"])
def test_discovery_can_be_stopped(kb_copy, tmp_path, how):
    (kb_copy / "moue.yaml").write_text(WS)
    env = {k: v for k, v in os.environ.items() if k != "MOUE_KB"}
    args = []
    if isinstance(how, list):
        args = how
    else:
        env["MOUE_KB"] = how.split("=", 1)[1]
    code, _, err = moue("animate", "--text", "ciao", "-o", tmp_path / "x.fap", *args, cwd=kb_copy, env=env)
    assert code == 0 and "knowledge base:" not in err and len(err.splitlines()) == 1


# -- the one check of a job's options: the CLI, a manifest row and the API decide alike (CR6, CR10) --------

OPTION_VALUES = [("fps", v) for v in (0, -25, float("nan"), float("inf"), 1001, 25, 0.5)] + \
    [("intensity", v) for v in (float("nan"), -1, 11, 0, 1.5)] + [("rate", v) for v in (0, float("inf"), 101, 12)] + \
    [("seed", v) for v in (-1, 3)] + [("speech", "nosuch"), ("tension", "huge"), ("articulation", "hypo")]


def _cli_accepts(run, tmp_path, name, value) -> bool:
    flag = f"--{name}"
    try:
        r = run("animate", "--text", "ciao", "-o", tmp_path / "c.fap", flag, str(value), "-q")
    except SystemExit as exc:                     # argparse's own refusal (exit 2)
        assert exc.code == 2
        return False
    return r.code == 0


def _api_accepts(name, value) -> bool:
    import moue
    from moue.errors import MoueError
    try:
        moue.animate(text="ciao", **{name: value})
        return True
    except MoueError as exc:
        assert exc.problems[0].render().startswith(f"--{name}: IN010 "), exc.problems[0].render()
        return False


def _manifest_accepts(tmp_path, name, value) -> tuple[bool, str]:
    from moue.batch import read_manifest, run as run_batch
    m = tmp_path / "m.jsonl"
    m.write_text(json.dumps({"id": "a", "text": "ciao", name: value}) + "\n")
    try:
        items = read_manifest(str(m))
    except Exception as exc:                          # refused when read: a located manifest error
        return False, str(exc)
    r = run_batch(items, tmp_path / "out", __import__("moue.kb.load", fromlist=["x"]).default_kb_dir(), 1,
                  progress=False)[0]
    return r["status"] == "ok", r.get("error", "")


@pytest.mark.parametrize("name,value", OPTION_VALUES, ids=[f"{n}={v}" for n, v in OPTION_VALUES])
def test_cr10_an_option_is_decided_alike_by_cli_manifest_and_api(run, tmp_path, name, value):
    cli = _cli_accepts(run, tmp_path, name, value) if not (name == "seed" and value == -1) else False
    api = _api_accepts(name, value)
    man, why = _manifest_accepts(tmp_path, name, value)
    assert cli == api == man, (cli, api, man, why)
    if not man:
        assert "m.jsonl:1:1:" in why and "internal error" not in why


# -- the final length, in seconds and frames (RES1, RES2) ------------------------------------------------

def test_res1_pauses_count_in_the_bound_and_cost_one_pass(tmp_path):
    doc = tmp_path / "p.apml"
    doc.write_text("<apml><rheme>" + " ".join('ciao<pause sec="60"/>' for _ in range(1500)) + "</rheme></apml>")
    import time
    t0 = time.perf_counter()
    code, _, err = moue("animate", doc, "-o", tmp_path / "p.fap")
    assert (code, err) == (1, f"{doc}: IN004 the animation lasts 90,405 s, beyond the longest utterance moue "
                              "animates (86400 s; MOUE_MAX_DURATION)\n")
    assert time.perf_counter() - t0 < 20 and not (tmp_path / "p.fap").exists()


def test_res1_insert_pauses_matches_the_one_at_a_time_rule(kb):
    """Each pause lengthens the silence at its boundary to at least its seconds, the rest shifts after it."""
    from moue.apml.timing import insert_pauses
    from moue.speech.builtin import text_to_utterance
    text = "la mamma, ciao bello. il gatto"
    utt = text_to_utterance(kb.language("it"), text, "<t>")
    new, added = insert_pauses(utt, [(8, 0.5), (8, 0.2), (0, 1.0), (len(text), 2.0)])
    assert abs(new.duration - utt.duration - sum(e for _, e in added)) < 1e-9
    starts = [p.start for p in new.phones]
    assert starts == sorted(starts) and all(p.end >= p.start for p in new.phones)
    comma = next(i for i, w in enumerate(new.words) if w.text == "mamma")
    after = new.phones[new.words[comma].last_phone + 1]
    assert after.base == "pause" and after.end - after.start >= 0.5 - 1e-9


def test_res2_frames_are_bounded_in_one_place(tmp_path):
    code, _, err = moue("animate", "--text", "ciao", "--fps", "10000", "-o", tmp_path / "x.fap")
    assert code == 2 and err.endswith("moue animate: error: argument --fps: must be above 0 (and at most 1000), got "
                                      "10000\n")
    env = {**os.environ, "MOUE_MAX_FRAMES": "10"}
    code, _, err = moue("animate", "--text", "ciao bello", "-o", tmp_path / "x.fap", env=env)
    assert code == 1 and "frames, more than the 10 of one animation (MOUE_MAX_FRAMES); lower the frame rate" in err


@pytest.mark.parametrize("var,value", [("MOUE_MAX_PHONES", "nan"), ("MOUE_MAX_PHONES", "inf"),
                                       ("MOUE_MAX_DURATION", "nan"), ("MOUE_MAX_INPUT_MB", "abc"),
                                       ("MOUE_MAX_FRAMES", "-1"), ("MOUE_MAX_AUDIO_MB", "0")])
def test_cr9_a_bad_limit_variable_is_a_usage_error(tmp_path, var, value):
    code, _, err = moue("animate", "--text", "ciao", "-o", tmp_path / "x.fap", env={**os.environ, var: value})
    assert (code, err) == (2, f"${var}: IN010 a limit is a number above 0, got {value!r} (unset it for the "
                              "default)\n")


# -- bounded reads (RES3) and readers that check every field (CR2, CR3, CR4, RES10, UN5, UN6) -------------

def test_res3_a_device_as_wav_is_refused_within_the_bound(tmp_path):
    code, _, err = moue("view", EXAMPLES / "anger.apml", "--wav", "/dev/zero", "-o", tmp_path / "x.html",
                        env={**os.environ, "MOUE_MAX_AUDIO_MB": "5"})
    assert (code, err) == (1, "/dev/zero: IN001 larger than 5 MB, the audio limit (MOUE_MAX_AUDIO_MB)\n")
    assert not (tmp_path / "x.html").exists()


def test_res3_a_fifo_in_the_snapshot_cache_is_not_read(tmp_path):
    cache = tmp_path / "cache"
    env = {**os.environ, "MOUE_CACHE_DIR": str(cache)}
    (tmp_path / "1").mkdir()
    (tmp_path / "2").mkdir()
    assert moue("animate", "--text", "ciao", "-o", tmp_path / "1" / "a.fap", "-q", env=env)[0] == 0
    entries = [p for p in (cache / "kb").rglob("*") if p.is_file()]
    assert entries
    for p in entries:
        p.unlink()
        os.mkfifo(p)
    code, _, err = moue("animate", "--text", "ciao", "-o", tmp_path / "2" / "a.fap", "-q", env=env, timeout=60)
    assert code == 0 and (tmp_path / "1" / "a.fap").read_bytes() == (tmp_path / "2" / "a.fap").read_bytes()


def _wav(path, tag=1, channels=1, rate=16000, bits=16, seconds=1.0, extensible=False):
    import struct
    align = channels * bits // 8
    n = int(rate * seconds)
    fmt = struct.pack("<HHIIHH", 0xFFFE if extensible else tag, channels, rate, rate * align, align, bits)
    if extensible:
        fmt += struct.pack("<HHI", 22, bits, 0x3F) + struct.pack("<H", tag) + bytes(14)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", n * align) + bytes(n * align)
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body)) + body)


@pytest.mark.parametrize("kind", ["pcm16", "pcm24-6ch", "float32", "extensible"])
def test_un6_valid_wavs_are_read_and_a_matching_length_does_not_warn(tmp_path, kind):
    wav = tmp_path / "a.wav"
    fap = tmp_path / "a.fap"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", fap, "-q")[0] == 0      # 62 frames: 2.44 s
    opts = {"pcm16": {}, "pcm24-6ch": {"bits": 24, "channels": 6}, "float32": {"tag": 3, "bits": 32},
            "extensible": {"bits": 24, "extensible": True}}[kind]
    _wav(wav, seconds=2.45, **opts)
    code, _, err = moue("view", fap, "--wav", wav, "-o", tmp_path / "a.html")
    assert (code, err) == (0, f"moue view: {tmp_path / 'a.html'}: 62 frames at 25 fps (2.44 s), with audio\n")


@pytest.mark.parametrize("body,why", [(b"", "the file is empty"), (b"RIFF\0\0\0\0WAVE", "no data chunk"),
                                      (b"junk", "no RIFF WAVE header")])
def test_un6_a_bad_wav_says_what_is_wrong(tmp_path, body, why):
    wav = tmp_path / "b.wav"
    wav.write_bytes(body)
    code, _, err = moue("view", EXAMPLES / "anger.apml", "--wav", wav, "-o", tmp_path / "a.html")
    assert (code, err) == (1, f"{wav}: IN001 not a WAV file: {why}\n")


TIMELINE_ATTACKS = {
    "faps-1000": ({"faps": "BIG"}, "faps[0]: a FAP number from 1 to 68, got 1000"),
    "faps-0": ({"faps": "ZERO"}, "faps[0]: a FAP number from 1 to 68, got 0"),
    "values-1e300": ({"values": "HUGE"}, "values: FAP values are numbers within +-1,000,000"),
    "phone-time-text": ({"phones": [{"symbol": "a", "start": "x", "end": 1, "word": 0}]},
                        'phones[0].start: a number, got "x"'),
    "word-text-number": ({"words": [{"text": 5, "start": 0, "end": 1, "chars": [0, 1]}]}, "words[0].text: text"),
}


@pytest.mark.parametrize("case", list(TIMELINE_ATTACKS))
def test_cr3_res10_json_timelines_are_checked_field_by_field(tmp_path, case):
    src = tmp_path / "t.json"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", src, "-q")[0] == 0
    doc = json.loads(src.read_text())
    change, why = TIMELINE_ATTACKS[case]
    change = {k: ([1000] + doc["faps"][1:] if v == "BIG" else [0] + doc["faps"][1:] if v == "ZERO" else
                  [[1e300] * len(doc["faps"])] * 3 if v == "HUGE" else v) for k, v in change.items()}
    bad = tmp_path / f"{case}.json"
    bad.write_text(json.dumps({**doc, **change}))
    for cmd, out in (("preview", "p.png"), ("view", "p.html"), ("render", "p.gif"), ("convert", "p.arkit.json")):
        code, _, err = moue(cmd, bad, "-o", tmp_path / out, *(["--format", "arkit"] if cmd == "convert" else []))
        assert (code, err) == (1, f"{bad}: IN002 not a moue JSON timeline: {why}\n"), cmd
        assert not (tmp_path / out).exists()


def test_cr3_a_deep_json_is_an_error_not_a_crash(tmp_path):
    deep = tmp_path / "d.json"
    deep.write_text("[" * 100000 + "]" * 100000)
    assert moue("preview", deep, "-o", tmp_path / "d.png") == (1, "", f"{deep}: IN002 not a moue JSON "
                                                                      "timeline: nested too deep\n")
    m = tmp_path / "m.jsonl"
    m.write_text("[" * 100000 + "]" * 100000 + "\n")
    assert moue("batch", m, "-o", tmp_path / "o") == (1, "", f"{m}:1:1: IN002 not an item: nested too deep\n")


@pytest.mark.parametrize("body,name", [("2.1 zero 25 0\n", "z.fap"), ("frame,time,open_jaw\n", "h.csv")])
def test_cr2_un5_a_stream_of_no_frames_is_refused_by_every_reader(tmp_path, body, name):
    src = tmp_path / name
    src.write_text(body)
    readers = (("preview", "p.png"), ("view", "p.html"), ("render", "p.gif"), ("convert", "p.arkit.json"))
    for cmd, out in readers[:3] if name.endswith(".csv") else readers:    # (convert reads a .csv as Live Link)
        code, _, err = moue(cmd, src, "-o", tmp_path / out, *(["--format", "arkit"] if cmd == "convert" else []))
        assert (code, err) == (1, f"{src}: IN002 the stream has no frames: nothing to show or convert\n"), cmd
        assert not (tmp_path / out).exists()


@pytest.mark.parametrize("fps", ["0.0001", "1e-300", "5000"])
def test_cr4_an_unplayable_frame_rate_is_refused(tmp_path, fps):
    fap = tmp_path / "a.fap"
    assert moue("animate", "--text", "ciao", "-o", fap, "-q")[0] == 0
    lines = fap.read_text().splitlines(keepends=True)
    head = lines[1].split()
    lines[1] = f"{head[0]} {head[1]} {fps} {head[3]}\n"
    fap.write_text("".join(lines))
    code, _, err = moue("render", fap, "-o", tmp_path / "a.gif")
    assert code == 1 and err.startswith(f"{fap}: IN002 the frame rate must be from 1 to 1000 fps, got ")
    assert ".moue" not in err and not (tmp_path / "a.gif").exists()


# -- data loss (DL1-DL5) ---------------------------------------------------------------------------------

def test_dl1_a_video_cut_short_replaces_nothing(tmp_path):
    out = tmp_path / "v.mp4"
    out.write_bytes(b"the video of yesterday")
    p = subprocess.run(f"ulimit -f 40; exec {sys.executable} -m moue render {EXAMPLES / 'anger.apml'} -o {out}",
                       shell=True, capture_output=True, text=True, timeout=300)
    assert p.returncode == 2 and p.stderr.startswith(f"{out}: IN009 ffmpeg did not finish the video (")
    assert out.read_bytes() == b"the video of yesterday"
    assert [x.name for x in tmp_path.iterdir()] == ["v.mp4"]


def test_dl2_dl4_batch_outputs_are_checked_before_any_work(tmp_path):
    m = tmp_path / "m.jsonl"
    m.write_text(json.dumps({"id": "x", "text": "ciao", "format": "arkit"}) + "\n"
                 + json.dumps({"id": "x.arkit", "text": "ciao", "format": "json"}) + "\n")
    code, _, err = moue("batch", m, "-o", tmp_path / "o")
    assert (code, err) == (2, f"{m}:2:1: IN001 x.arkit.json: the json output of item 'x.arkit' is also the arkit "
                              "output of item 'x'; give the item another id\n")
    assert not (tmp_path / "o").exists()
    doc = tmp_path / "d.apml"
    doc.write_text((EXAMPLES / "anger.apml").read_text())
    m.write_text(json.dumps({"id": "d", "input": str(doc), "format": "fap"}) + "\n"
                 + json.dumps({"id": "e", "text": "ciao", "format": "csv"}) + "\n")
    (tmp_path / "e.csv").write_text("precious")
    m2 = tmp_path / "e.csv"
    code, _, err = moue("batch", m, "-o", tmp_path)
    assert code == 0                                     # d.fap and e.csv: neither is read by the batch
    m2.write_text("id,text,format\ne,ciao,csv\n")
    code, _, err = moue("batch", m2, "-o", tmp_path)
    assert (code, err) == (2, f"{m2}:2:1: IN001 e.csv: the csv output of item 'e' is also the manifest; give the "
                              "item another id\n")
    assert m2.read_text() == "id,text,format\ne,ciao,csv\n"
    rep = tmp_path / "r"
    rep.mkdir()
    (rep / "report.jsonl").write_text(json.dumps({"id": "a", "text": "ciao"}) + "\n")
    code, _, err = moue("batch", rep / "report.jsonl", "-o", rep)
    assert (code, err) == (2, f"{rep / 'report.jsonl'}: IN001 the report would overwrite the manifest; choose "
                              "another -o\n")


def test_dl2_csv_and_livelink_have_their_own_names(tmp_path):
    m = tmp_path / "m.jsonl"
    m.write_text(json.dumps({"id": "both", "text": "ciao", "format": ["csv", "livelink"]}) + "\n")
    assert moue("batch", m, "-o", tmp_path / "o", "-q")[0] == 0
    assert sorted(p.name for p in (tmp_path / "o").iterdir() if p.is_file()) == \
        ["both.csv", "both.livelink.csv", "report.jsonl"]


@pytest.mark.parametrize("what", ["stdin", "style", "kb-file", "kb-lexicon"])
def test_dl3_every_file_a_run_read_is_an_input(kb_copy, tmp_path, what):
    doc = tmp_path / "s.apml"
    doc.write_text((EXAMPLES / "anger.apml").read_text())
    style = tmp_path / "st.yaml"
    style.write_text((kb_copy / "expressions/styles/default.yaml").read_text())
    (kb_copy / "moue.yaml").write_text(WS)
    target, args, stdin, name = {
        "stdin": (doc, ["-"], doc, "the document read on stdin"),
        "style": (style, [doc, "--style", style], None, f"the style {style}"),
        "kb-file": (kb_copy / "rules/it/speech.yaml", [doc], None, "rules/it/speech.yaml"),
        "kb-lexicon": (kb_copy / "rules/it/lexicon.tsv", [doc], None, "rules/it/lexicon.tsv"),
    }[what]
    before = target.read_bytes()
    shown = target.relative_to(kb_copy) if what.startswith("kb") else target
    with open(stdin or os.devnull, "rb") as fh:
        fmt = "rhubarb" if what == "kb-lexicon" else "fap"         # a format that writes the file's extension
        p = subprocess.run([sys.executable, "-m", "moue", "animate", *map(str, args), "-o", str(shown), "--format",
                            fmt], stdin=fh, capture_output=True, text=True, cwd=kb_copy, timeout=120)
    assert p.returncode == 2 and p.stderr.startswith(f"{shown}: IN001 is also a file this run read ({name}")
    assert target.read_bytes() == before


def test_dl5_the_api_writes_no_empty_wav(tmp_path):
    import moue
    from moue.errors import MoueError
    wav = tmp_path / "a.wav"
    wav.write_bytes(b"RIFF precious")
    anim = moue.animate(text="ciao")
    with pytest.raises(MoueError) as exc:
        anim.write(tmp_path / "a.fap", wav=wav)
    assert exc.value.problems[0].render() == (f"{wav}: IN010 this animation has no audio to write: animate it "
                                              "with speech='festival' or 'espeak' and audio=True; nothing written")
    assert wav.read_bytes() == b"RIFF precious" and not (tmp_path / "a.fap").exists()


# -- processes and resources (RES4-RES9) -----------------------------------------------------------------

def test_res4_the_page_is_written_in_blocks_and_decodes_exactly(tmp_path):
    """Blocks of CHUNK frames, each frame stored as a difference: the page's own decoding gives the frames."""
    import base64
    import gzip

    import numpy as np

    from moue.player import page as P
    from moue.player.geometry import geometry
    rng = np.random.default_rng(1)
    F = P.CHUNK + 37
    values = np.cumsum(rng.normal(0, 40, (F, 68)), axis=0).clip(-900, 900)
    data, blob = P.page_data(values, 25.0, title="t", tiers={}, faps={"open_jaw": values[:, 2]}, curves={})
    raw = np.frombuffer(gzip.decompress(base64.b64decode("".join(blob))), "<i2")
    per, off, out = data["per"], 0, [np.zeros(p * F, np.int16) for p in data["per"]]
    for c0 in range(0, F, data["chunk"]):                # what split() in player.html does
        m = min(data["chunk"], F - c0)
        for k, p in enumerate(per):
            block = raw[off:off + p * m].reshape(m, p)
            out[k][c0 * p:(c0 + m) * p] = np.cumsum(block, axis=0, dtype=np.int16).ravel()
            off += p * m
    assert off == len(raw)
    geo = geometry(values)
    first = next(iter(geo.shapes))
    want = P._q(geo.shapes[first], P.Q).astype(np.int16).ravel()
    assert np.array_equal(out[0], want)
    assert np.array_equal(out[-1], P._q(values[:, 2], 1.0).astype(np.int16))


def test_res7_jobs_are_capped_by_cores_and_items(tmp_path):
    m = tmp_path / "m.jsonl"
    m.write_text(json.dumps({"id": "a", "text": "ciao"}) + "\n")
    code, _, err = moue("batch", m, "-o", tmp_path / "o", "-j", "99999999999999999999")
    assert code == 0 and "1 done" in err


def test_res8_sigterm_stops_a_batch_with_a_report(tmp_path):
    import signal
    import time
    m = tmp_path / "m.jsonl"
    m.write_text("".join(json.dumps({"id": f"i{k}", "text": "la mamma e il papà " * 20}) + "\n" for k in range(200)))
    proc = subprocess.Popen([sys.executable, "-m", "moue", "batch", str(m), "-o", str(tmp_path / "o"), "-j", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    state = tmp_path / "o" / ".moue-batch"
    deadline = time.time() + 120
    # a worker writes an item's state file just before the parent counts the item: with two workers up
    # to two finished items may not be counted yet when the signal comes (CI once saw 1 of 2), so wait
    # for four to have at least two in the report
    while time.time() < deadline and not (state.is_dir() and len(list(state.glob("*.json"))) >= 4):
        time.sleep(0.1)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143
    done = [json.loads(x) for x in (tmp_path / "o" / "report.jsonl").read_text().splitlines()]
    assert 2 <= len(done) < 200 and all(r["status"] == "ok" for r in done)
    assert f"moue batch: stopped after {len(done)} of 200 item(s)" in err


def test_res9_workers_die_with_their_parent(tmp_path):
    import signal
    import time
    m = tmp_path / "m.jsonl"
    m.write_text("".join(json.dumps({"id": f"i{k}", "text": "la mamma e il papà " * 20}) + "\n" for k in range(200)))
    proc = subprocess.Popen([sys.executable, "-m", "moue", "batch", str(m), "-o", str(tmp_path / "o"), "-j", "2"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    kids: list[int] = []
    while time.time() < deadline and len(kids) < 2:
        kids = [int(p) for p in os.listdir("/proc") if p.isdigit() and _ppid(int(p)) == proc.pid]
        time.sleep(0.1)
    assert len(kids) >= 2
    time.sleep(1.0)
    proc.send_signal(signal.SIGKILL)
    proc.wait(10)
    deadline = time.time() + 15
    while time.time() < deadline and any(_alive(k) for k in kids):
        time.sleep(0.1)
    assert not any(_alive(k) for k in kids)


def _ppid(pid: int) -> int:
    try:
        return int(open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[1])
    except (OSError, IndexError, ValueError):
        return -1


def _alive(pid: int) -> bool:
    try:
        state = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_res9_temp_folders_of_dead_runs_are_swept(tmp_path):
    import tempfile
    dead = Path(tempfile.gettempdir()) / "moue-999999999-render-x"
    dead.mkdir(exist_ok=True)
    (dead / "audio.wav").write_bytes(b"left by a killed run")
    assert moue("render", EXAMPLES / "anger.apml", "-o", tmp_path / "a.gif", "-q")[0] == 0
    assert not dead.exists()


def test_res5_a_gif_is_streamed_and_capped(tmp_path):
    from PIL import Image
    gif = tmp_path / "a.gif"
    assert moue("render", EXAMPLES / "anger.apml", "-o", gif, "-q")[0] == 0
    im = Image.open(gif)
    frames = 1
    while True:
        try:
            im.seek(im.tell() + 1)
            frames += 1
        except EOFError:
            break
    assert frames == 62 and im.info["duration"] == 40 and im.info["loop"] == 0
    code, _, err = moue("render", EXAMPLES / "anger.apml", "-o", gif, "--width", "4096")
    assert (code, err) == (2, "--width: IN010 the width must be 16 to 1920 pixels, got 4096\n")
    code, _, err = moue("render", EXAMPLES / "anger.apml", "-o", tmp_path / "b.gif",
                        env={**os.environ, "MOUE_MAX_GIF_FRAMES": "10"})
    assert (code, err) == (2, f"{tmp_path / 'b.gif'}: IN010 a GIF of 62 frames is more than the 10 of a GIF "
                              "(MOUE_MAX_GIF_FRAMES): render .mp4 or .webm\n")


# -- names (CR1, UN9) and manifests (CR5, UN3, UN4, UN11, UN15) ------------------------------------------

NAMES = ["café", "日本", "a\tb", "n\nl", "Größe", "x\x1b[31m", "sp ace", "\u2028line"]


@pytest.mark.parametrize("name", NAMES, ids=range(len(NAMES)))
def test_cr1_un9_any_file_name_writes_a_readable_fap_and_one_line_messages(run, tmp_path, name):
    out = tmp_path / f"{name}.fap"
    r = run("animate", "--text", "ciao", "-o", out)
    assert r.code == 0 and len(r.err.splitlines()) == 1 and "\x1b" not in r.err
    from moue.io.fapfile import read_fap
    head = out.read_text(encoding="ascii").splitlines()[1].split()
    assert len(head) == 4 and head[0] == "2.1" and head[1].isascii() and head[1].isprintable()
    assert read_fap(out.read_text(), str(out)).values.shape[0] == int(head[3])
    r = run("animate", "--text", "ciao", "-o", tmp_path / "nodir" / f"{name}.fap")
    assert r.code == 2 and len(r.err.splitlines()) == 1 and "\x1b" not in r.err


@pytest.mark.parametrize("body,message", [
    (b"\xef\xbb\xbfid,text\na,ciao\n", None),
    ("id,text\na,caf\xe9\n".encode("latin-1"), "m.csv:2:1: IN002 the manifest is not UTF-8 (save it as UTF-8; "
                                                "Latin-1 and other encodings are not read)"),
    ("id,text\na,ciao\n".encode("utf-16"), "m.csv:1:1: IN002 the manifest is UTF-16 (save it as UTF-8)"),
    (b"id,text,text\na,ciao,x\n", "m.csv:1:1: IN002 the column 'text' appears twice"),
    (b'id,text\na,"ciao\nbello"\nb,x,y\n', "m.csv:4:1: IN002 3 cells, the header has 2"),
    (b"id,text\na," + b"x" * 140000 + b"\n", "m.csv:2:1: IN002 not a CSV row: field larger than field limit (131072)"),
    (b"id,input\na,nowhere.apml\n", "m.csv:2:1: IN001 input: the file '{d}/nowhere.apml' does not exist"),
    (b"id,input\na,.\n", "m.csv:2:1: IN001 input: the file '{d}' is a folder"),
    (b"id,text\n" + "\u00e9".encode() * 150 + b",ciao\n", "m.csv:2:1: IN002 the id '" + "\u00e9" * 60),
], ids=["bom", "latin-1", "utf-16", "dup-column", "multiline", "big-cell", "missing", "folder", "long-id"])
def test_cr5_un3_un4_manifests(tmp_path, body, message):
    m = tmp_path / "m.csv"
    m.write_bytes(body)
    code, _, err = moue("batch", "m.csv", "-o", tmp_path / "o", "-q", cwd=tmp_path)
    if message is None:
        assert code == 0
    else:
        assert code in (1, 2) and err.startswith(message.replace("{d}", str(tmp_path))), err


@pytest.mark.parametrize("item,message", [
    ({"id": "a", "text": None}, "m.jsonl:1:1: IN002 text: not a text: null"),
    ({"id": "a", "text": ["ciao"]}, 'm.jsonl:1:1: IN002 text: not a text: ["ciao"]'),
    ({"id": "a\u0000b", "text": "ciao"}, "m.jsonl:1:1: IN002 the id 'a\\x00b' cannot name a file"),
    ({"id": "a", "text": "ciao", "intensity": float("nan")}, "m.jsonl:1:1: IN010 intensity: an intensity"),
    ({"id": "a", "text": "ciao", "fps": float("nan")}, "m.jsonl:1:1: IN010 fps: frames per second"),
])
def test_un11_cr6_manifest_values_are_typed(tmp_path, item, message):
    m = tmp_path / "m.jsonl"
    m.write_text(json.dumps(item) + "\n")
    code, _, err = moue("batch", "m.jsonl", "-o", tmp_path / "o", "-q", cwd=tmp_path)
    assert code in (1, 2) and message in err, err
    assert "internal error" not in err


def test_un15_one_document_or_an_empty_out_is_not_a_batch(tmp_path):
    code, _, err = moue("batch", EXAMPLES / "anger.apml", "-o", tmp_path / "o")
    assert (code, err) == (2, f"{EXAMPLES / 'anger.apml'}: IN010 a manifest is a .csv or .jsonl list of items "
                              "(or a folder, or a glob); for one .apml document use moue animate\n")
    code, _, err = moue("batch", EXAMPLES / "anger.apml", "-o", "")
    assert code == 2 and err.endswith("error: argument -o/--out: an empty name; give a file or folder\n")


# -- YAML (CR8, UN7), styles (UN8), Greta importers (CR7), espeak-ng (UN1, UN13), stdout (UN2) -------------

@pytest.mark.parametrize("text,message", [
    ("a: &a [*a]\n", "1:4: KB001 a YAML alias refers to the value that contains it (a cycle); write the data out"),
    ("a: &a {b: *a}\n", "1:4: KB001 a YAML alias refers to the value that contains it (a cycle)"),
    ("a: " + "[" * 100000 + "]" * 100000 + "\n", "1:204: KB001 the values nest more than 200 levels deep"),
], ids=["seq-cycle", "map-cycle", "deep"])
def test_cr8_yaml_cycles_and_depth_are_located(kb_copy, text, message):
    (kb_copy / "rules/qualifiers.yaml").write_text(text)
    code, out, _ = moue("validate", kb_copy, timeout=60)
    assert code == 1 and out.startswith(f"{kb_copy}/rules/qualifiers.yaml:{message}")


def test_cr8_a_codec_that_is_not_a_text_encoding_is_refused(kb_copy):
    man = kb_copy / "rules/it/language.yaml"
    man.write_text(man.read_text().replace("encoding: latin-1", "encoding: rot13"))
    code, out, _ = moue("validate", kb_copy)
    assert code == 1 and out.startswith(f"{man}:73:13: KB012 festival.encoding: not a text encoding Python knows")


def test_un7_numbers_with_an_exponent(tmp_path):
    from moue.kb.load.yamlload import load_text
    assert load_text("a: 1e-3\nb: -2E5\nc: 1.5e-3\nd: 1e\n", "t").data == {"a": 0.001, "b": -2e5, "c": 0.0015, "d": "1e"}
    tg = tmp_path / "a.TextGrid"
    code, out, _ = moue("phonemes", "ciao", "--format", "textgrid")
    end = max(re.findall(r"xmax = ([0-9.]+)", out), key=float)            # the end of the last interval
    tg.write_text(out.replace(f"xmax = {end}", "xmax = 1e9"))
    code, _, err = moue("animate", "--timing", tg, "-o", tmp_path / "a.fap")
    assert code == 1 and "IN004" in err and "beyond the longest utterance" in err


def test_un8_a_style_period_of_zero_is_refused_where_it_is(tmp_path):
    from conftest import ROOT
    style = tmp_path / "s.yaml"
    style.write_text((ROOT / "expressions/styles/default.yaml").read_text()
                     .replace("period: {min: 2.0, max: 6.0}", "period: {min: 0, max: 0}"))
    code, _, err = moue("animate", EXAMPLES / "anger.apml", "--style", style, "-o", tmp_path / "a.fap")
    line = next(k for k, text in enumerate(style.read_text().splitlines(), 1) if "period: {min: 0, max: 0}" in text)
    assert code == 1 and err.startswith(f"{style}:{line}:19: KB012 head.idle.period.min: Input should be greater than 0")
    style.write_text(style.read_text().replace("period: {min: 0, max: 0}", "period: {min: 6, max: 2}"))
    code, _, err = moue("animate", EXAMPLES / "anger.apml", "--style", style, "-o", tmp_path / "a.fap")
    assert (code, err) == (1, f"{style}:{line}:13: KB012 head.idle.period: min 6 is above max 2\n")


@pytest.mark.parametrize("xml,message", [
    ('<lipdata><vowel name="a"><consonant name="b"><target name="ULO" apex="1" middle="1" apextime="0.5"/>'
     '</consonant></vowel></lipdata>', "2:1: IN002 <consonant name='b'> of <vowel name='a'> has no target for"),
    ('<lipdata><vowel name="a"><consonant name="b"><target name="ULO" apex="inf" middle="1" apextime="0.5"/>'
     '</consonant></vowel></lipdata>', "IN002 <target name='ULO'> needs a number within +-1000 for 'apex'"),
])
def test_cr7_greta_lip_targets_are_complete_and_bounded(tmp_path, xml, message):
    src = tmp_path / "LipData.xml"
    src.write_text(xml.replace("<consonant", "\n<consonant", 1))
    code, _, err = moue("kb", "import-greta", src, "-o", tmp_path / "out")
    assert code == 1 and message in err and not (tmp_path / "out").exists()


@pytest.mark.parametrize("decl,message", [
    ('<actiondeclaration><fap num="3" value="5"/></actiondeclaration>', "IN002 <actiondeclaration> needs a name"),
    ('<actiondeclaration name="AU1"><fap num="3" value="inf"/></actiondeclaration>',
     "IN002 fap needs integer 'num' and a 'value' within +-1,000,000 FAPU"),
])
def test_cr7_greta_actions_are_named_and_bounded(tmp_path, decl, message):
    src = tmp_path / "aulibrary.xml"
    src.write_text(f"<aulibrary>{decl}</aulibrary>")
    code, _, err = moue("kb", "import-greta-actions", src, "-o", tmp_path / "a.yaml")
    assert code == 1 and message in err and not (tmp_path / "a.yaml").exists()


def test_cr7_an_action_name_with_a_newline_is_quoted(tmp_path):
    import yaml
    src = tmp_path / "aulibrary.xml"
    src.write_text('<aulibrary><actiondeclaration name="AU1&#10;evil: x"><fap num="3" value="5"/>'
                   '</actiondeclaration></aulibrary>')
    assert moue("kb", "import-greta-actions", src, "-o", tmp_path / "a.yaml")[0] == 0
    assert list(yaml.safe_load((tmp_path / "a.yaml").read_text())["actions"]) == ["AU1\nevil: x"]


def test_un2_a_full_stdout_after_the_files_says_they_were_written(tmp_path):
    with open("/dev/full", "w") as full:
        p = subprocess.run([sys.executable, "-m", "moue", "kb", "new", "fi", "--from", "it", "-o",
                            str(tmp_path / "kb"), "--list"], stdout=full, stderr=subprocess.PIPE, text=True, timeout=120)
    assert p.returncode == 2 and p.stderr.startswith("<stdout>: IN001 cannot write: No space left on device (")
    assert "file(s) were written" in p.stderr and (tmp_path / "kb" / "rules" / "fi" / "language.yaml").is_file()


# -- the campaign as a generated family: any name, any option value, through the whole CLI ------------------
# Short form in the suite (60 examples each); MOUE_SOAK=1 runs 5,000 each. Every case is bounded: it ends
# in CASE_SECONDS and within CASE_MB of traced memory, with a documented exit code (never 70, the internal
# error) and one-line messages.

CASE_SECONDS, CASE_MB = 20.0, 300.0
WORST = {"cases": 0, "seconds": 0.0, "mb": 0.0}
name_chars = st.sampled_from(CATEGORY_CHARS + "<>&@\"'`$;|\\ .-_")
names = st.text(name_chars, min_size=1, max_size=24).filter(lambda n: "/" not in n and "\x00" not in n
                                                            and n not in (".", ".."))
option_values = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30),
                          st.text(max_size=12), st.sampled_from(["nan", "inf", "-0", "1e309", "", " 25", "0x19"]))


def _bounded_run(*args):
    import contextlib
    import io
    import time
    import tracemalloc

    from moue.cli import main
    tracemalloc.start()
    t0 = time.perf_counter()
    err_buf, out_buf = io.StringIO(), io.StringIO()
    try:
        with contextlib.redirect_stderr(err_buf), contextlib.redirect_stdout(out_buf):
            code = main([str(a) for a in args])
    except SystemExit as exc:                            # argparse: a usage error
        code = exc.code
    err = err_buf.getvalue()
    seconds = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1] / 1e6
    tracemalloc.stop()
    WORST["seconds"], WORST["mb"] = max(WORST["seconds"], seconds), max(WORST["mb"], peak)
    WORST["cases"] += 1
    if os.environ.get("MOUE_SOAK_REPORT"):            # the soak's worst case, for the closing numbers
        Path(os.environ["MOUE_SOAK_REPORT"]).write_text(json.dumps(WORST) + "\n")
    assert seconds < CASE_SECONDS and peak < CASE_MB, (args, seconds, peak)
    assert code in (0, 1, 2), (args, code, err)
    lines = [x for x in err.splitlines() if x]
    assert all(not x.startswith("moue: internal error") and "Traceback" not in x for x in lines), err
    return code, err


@given(name=names)
def test_soak_any_output_name_is_written_readable_or_refused_in_one_line(tmp_path_factory, name):
    d = tmp_path_factory.mktemp("n")
    out = d / f"{name}.fap"
    code, err = _bounded_run("animate", "--text", "ciao", "-o", out)
    if code == 0:
        from moue.io.fapfile import read_fap
        text = out.read_text(encoding="ascii")          # the .fap is ASCII, whatever its name
        assert read_fap(text, "x").values.shape[0] == int(text.splitlines()[1].split()[3])
        assert len(err.splitlines()) == 1 and "\x1b" not in err and "\n" not in err[:-1]
    assert [p for p in d.iterdir() if ".moue" in p.name] == []     # never a staged file left


@given(option=st.sampled_from(["--fps", "--intensity", "--rate", "--seed", "--dat-fps"]), value=option_values)
def test_soak_any_option_value_is_taken_or_refused_located(tmp_path_factory, option, value):
    d = tmp_path_factory.mktemp("o")
    code, err = _bounded_run("animate", "--text", "ciao", "-o", d / "x.fap", option, str(value), "-q")
    assert (code == 0) == (d / "x.fap").exists()


def test_dl3_the_api_keeps_its_own_reads_and_no_one_elses(tmp_path):
    """An Animation's write() never replaces a file its animate() read (the style here), and those reads
    do not stop another run's writes (a KB tool called after it in the same process)."""
    import moue
    from moue.errors import MoueError
    style = tmp_path / "st.yaml"
    from conftest import ROOT
    style.write_text((ROOT / "expressions/styles/default.yaml").read_text())
    anim = moue.animate(EXAMPLES / "anger.apml", style=str(style))
    before = style.read_bytes()
    with pytest.raises(MoueError) as exc:
        anim.write(style, fmt="fap")
    assert exc.value.problems[0].render().startswith(f"{style}: IN001 is also a file this run read (the style")
    assert style.read_bytes() == before
    from moue.io.atomic import write_output
    write_output(style, "changed by another run\n")            # a later run may write it
    assert style.read_text() == "changed by another run\n"

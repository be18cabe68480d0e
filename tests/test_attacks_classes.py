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
import subprocess
import sys
import unicodedata
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st
from lxml import html as lhtml

from conftest import EXAMPLES

HAS_CHROMIUM = bool(__import__("shutil").which("chromium"))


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


@pytest.fixture(scope="module")
def browser():
    if not HAS_CHROMIUM:
        pytest.skip("needs Debian's chromium (.ci/run installs it)")
    from browser import Browser
    b = Browser(1000, 900)
    yield b
    b.close()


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
    fest = lk.manifest.festival.model_construct(**{**dict(lk.manifest.festival), "voice": "x) (system \"id\")"})
    bad = type("LK", (), {"manifest": lk.manifest.model_construct(**{**dict(lk.manifest), "festival": fest}),
                          "manifest_path": lk.manifest_path, "id": "it"})()
    with pytest.raises(MoueError) as exc:
        festival_utterance(bad, "ciao")
    assert exc.value.problems[0].render().startswith("rules/it/language.yaml:1:1: KB012 festival.voice: a Festival voice")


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
    assert err == (f"{link}:1:1: KB012 not an agent style: a style is a mapping with the keys blink, description, "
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

"""Rough edges a new user hit (issue 21): the real console script, the exact stderr line and exit code."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

from conftest import EXAMPLES, ROOT


def moue(*args, cwd=None):
    p = subprocess.run([sys.executable, "-m", "moue", *map(str, args)], capture_output=True, text=True, cwd=cwd,
                       timeout=300)
    return p.returncode, p.stdout, p.stderr


def test_success_says_what_was_written(tmp_path):
    out = tmp_path / "a.fap"
    assert moue("animate", EXAMPLES / "anger.apml", "-o", out, "--style", "none") == (
        0, "", f"moue animate: {out}: fap, 62 frames at 25 fps (2.44 s), 39 FAPs; timing builtin, language it, "
        "emotion the document's affects (anger, joy)\n")
    assert moue("animate", EXAMPLES / "aba.tsv", "-o", out, "--style", "none") == (
        0, "", f"moue animate: {out}: fap, 24 frames at 25 fps (0.92 s), 23 FAPs; timing --timing "
        f"{EXAMPLES / 'aba.tsv'}, language it, emotion neutral\n")      # a timing file as INPUT, no affect
    assert moue("animate", EXAMPLES / "anger.apml", "-o", out, "-q") == (0, "", "")
    code, _, err = moue("schemas", "--check", "--kb", ROOT)
    assert (code, err) == (0, f"moue schemas: {ROOT}/schemas: every schema is up to date\n")


def test_the_documents_language_is_honoured(tmp_path):
    code, _, err = moue("animate", EXAMPLES / "hello.apml", "-o", tmp_path / "h.fap")
    assert (code, err) == (1, "rules/en/language.yaml: KB003 language 'en' has no built-in speech model "
                              "(files.speech); use --speech espeak or --speech festival or --timing FILE\n")
    doc = tmp_path / "fi.apml"
    doc.write_text('<apml xml:lang="fi"><rheme>hyvää päivää</rheme></apml>')
    code, _, err = moue("animate", doc, "-o", tmp_path / "f.fap")
    assert (code, err) == (1, f"{doc}:2:1: KB030 the document's language 'fi' (xml:lang) is not in the knowledge "
                              "base (cs, de, en, es, it, ja); give --lang\n")
    code, _, err = moue("animate", doc, "-o", tmp_path / "f.fap", "--lang", "it", "-q")
    assert code == 0


@pytest.mark.skipif(shutil.which("festival") is None, reason="needs Festival (.ci/run installs it)")
def test_english_document_with_festival(tmp_path):
    code, _, err = moue("animate", EXAMPLES / "hello.apml", "--speech", "festival", "-o", tmp_path / "h.fap")
    assert code == 0 and "timing festival, language en" in err


def test_unknown_options_and_missing_inputs(tmp_path):
    code, _, err = moue("animate", EXAMPLES / "anger.apml", "-o", tmp_path / "a.fap", "--emotions", "joy")
    assert code == 2 and err.splitlines()[-1] == ("moue: error: unrecognized arguments: --emotions joy; did you mean "
                                                  "--emotion?")
    assert moue("animate", "-o", tmp_path / "a.fap") == (
        2, "", "moue animate: IN010 give INPUT (an APML document or a .txt file), --text TEXT or --timing FILE\n")
    code, _, err = moue("phonemes", "ciao", "--kb", tmp_path / "nope")
    assert (code, err) == (2, f"--kb: IN001 the folder '{tmp_path / 'nope'}' does not exist\n")


def test_textgrid_times_have_no_float_noise():
    code, out, _ = moue("phonemes", "la mamma mostra il quadro", "--format", "textgrid")
    times = [line.split("=")[1].strip() for line in out.splitlines() if line.strip().startswith(("xmin", "xmax"))]
    assert code == 0 and times and all(len(t.split(".")[-1]) <= 6 for t in times if "." in t)


def test_preview_view_render_read_moues_own_timelines(tmp_path):
    for ext in (".json", ".csv"):
        t = tmp_path / f"t{ext}"
        assert moue("animate", EXAMPLES / "anger.apml", "-o", t, "-q")[0] == 0
        assert moue("preview", t, "-o", tmp_path / f"p{ext}.png") == (
            0, "", f"moue preview: {tmp_path / f'p{ext}.png'}: 62 of 62 frames\n")
        page = tmp_path / f"v{ext}.html"
        assert moue("view", t, "-o", page)[2] == (f"moue view: {page}: 62 frames at 25 fps (2.44 s), silent "
                                                  "(--wav FILE gives it its audio)\n")
    assert moue("preview", EXAMPLES / "anger.apml", "-o", tmp_path / "x.png") == (
        2, "", f"{EXAMPLES / 'anger.apml'}: IN010 moue preview reads a .fap file or moue's .json / .csv "
        "timeline; for an APML document or a text use moue view or moue render\n")


def test_plot_styles_are_distinct():
    from moue.io.plot import styles
    seven = ["neutral", "joy", "surprise", "fear", "anger", "disgust", "sadness"]
    got = styles(seven)
    assert len(set(got)) == 7 and got[0] == ("tab:blue", "-") and got[1] == ("tab:red", ":")
    assert len(set(styles(["joy", "joy", "x", "y"]))) == 4


def test_help_lists_the_kbs_languages_and_emotions_and_stdin_works(tmp_path):
    code, out, _ = moue("animate", "--help")
    flat = " ".join(out.split())
    assert code == 0 and "(this KB: cs, de, en, es, it, ja)" in flat and "(this KB: neutral, joy, surprise" in flat
    p = subprocess.run([sys.executable, "-m", "moue", "animate", "-", "-o", "-", "--format", "rhubarb", "-q"],
                       input=(EXAMPLES / "anger.apml").read_bytes(), capture_output=True, timeout=120)
    assert p.returncode == 0 and b'"mouthCues"' in p.stdout
    p = subprocess.run([sys.executable, "-m", "moue", "animate", "-", "-o", str(tmp_path / "t.fap")],
                       input=b"la mamma", capture_output=True, timeout=120)
    assert p.returncode == 0 and b"31 frames" in p.stderr


def test_explain_prepares_the_input_as_animate_does(tmp_path):
    """Issue 32 item 3: `moue explain --fap` runs the application layer animate runs: the document's
    xml:lang, --speech, the tag pre-check, the x-rate check (it used to read English by the Italian rules)."""
    code, _, err = moue("explain", EXAMPLES / "hello.apml", "--fap", "open_jaw", "--at", "0.5")
    assert (code, err) == moue("animate", EXAMPLES / "hello.apml", "-o", tmp_path / "h.fap")[::2] == (
        1, "rules/en/language.yaml: KB003 language 'en' has no built-in speech model (files.speech); use "
        "--speech espeak or --speech festival or --timing FILE\n")
    code, out, err = moue("explain", EXAMPLES / "hello.apml", "--fap", "open_jaw", "--at", "0.5", "--speech", "espeak")
    assert code == 0 and out.startswith("frame 12 at 0.4800 s: FAP 3 open_jaw = "), (out, err)
    doc = tmp_path / "x.apml"
    doc.write_text('<apml><rheme affect="wonder">ciao</rheme></apml>')
    assert moue("explain", doc, "--fap", "3", "--at", "0")[::2] == moue("animate", doc, "-o", tmp_path / "x.fap")[::2]
    assert moue("explain", doc, "--fap", "3", "--at", "0")[0] == 1


def test_no_module_below_the_application_layer_imports_the_cli():
    """Issue 32 item 3: the layers go cli -> commands -> app -> the engine; the API and batch use app."""
    import ast
    pkg = ROOT / "engine" / "moue"
    bad = []
    for path in sorted(pkg.rglob("*.py")):
        if path.name in ("cli.py", "commands.py", "__main__.py"):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            names = [node.module or ""] if isinstance(node, ast.ImportFrom) else \
                [a.name for a in node.names] if isinstance(node, ast.Import) else []
            names += [f"{node.module}.{a.name}" for a in node.names] if isinstance(node, ast.ImportFrom) else []
            if any(n in ("moue.commands", "moue.cli") for n in names):
                bad.append(f"{path.relative_to(pkg)}:{node.lineno}")
    assert bad == []


def test_a_wikipron_list_is_not_stamped_as_gruut(tmp_path):
    src = tmp_path / "it_broad.tsv"
    src.write_text("casa\tˈk a z a\n")                  # space-separated IPA, as WikiPron writes it
    out = tmp_path / "lex.tsv"
    code, _, err = moue("kb", "import-lexicon", src, "--lang", "it", "-o", out)
    head = out.read_text().splitlines()
    assert code == 0 and head[1] == "# Source: it_broad.tsv (a word<TAB>IPA list, e.g. WikiPron); check its licence"
    assert head[2] == "# Licence: that of the source list" and "gruut" not in "\n".join(head[:4])


def test_a_text_in_another_language_is_flagged():
    code, _, err = moue("phonemes", "Hello world, how are you")
    assert code == 0 and err == ("<text>: warning: none of its 5 words is in the 'it' lexicon (all read by letter "
                                 "rules): is the language right? (--lang, or xml:lang on <apml>)\n")
    assert moue("phonemes", "la mamma mostra il quadro")[2] == ""


def test_exit_codes_agree_with_the_documentation(tmp_path):
    doc = (ROOT / "docs" / "errors.md").read_text()
    assert "an input file that is missing or unreadable included" in doc
    assert moue("curves", tmp_path / "nope.tsv") == (1, "", f"{tmp_path / 'nope.tsv'}: IN001 file not found\n")
    assert moue("curves", EXAMPLES / "aba.tsv", "--fps", "0")[0] == 2                     # usage
    assert moue("animate", EXAMPLES / "anger.apml", "-o", tmp_path / "no" / "x.fap")[0] == 2   # output
    code, _, err = moue("explain", EXAMPLES / "anger.apml", "--at", "1", "--fap", "smile")
    assert code == 1 and err == ("--fap: IN010 unknown FAP 'smile'; FAPs are numbers 3-68 or MPEG-4 names such as "
                                 "open_jaw, lower_t_midlip, raise_b_midlip, stretch_l_cornerlip, stretch_r_cornerlip, "
                                 "lower_t_lip_lm\n")


def test_an_internal_error_is_one_line_and_exit_70(monkeypatch, capsys):
    """A bug in moue (here: a command that raises) is reported in one line, exit 70, no traceback."""
    from moue import commands
    from moue.cli import main

    def broken(args):
        raise RuntimeError("boom")
    monkeypatch.setattr(commands, "cmd_phonemes", broken)
    monkeypatch.delenv("MOUE_DEBUG", raising=False)
    assert main(["phonemes", "ciao"]) == 70
    assert capsys.readouterr().err == ("moue: internal error: RuntimeError: boom (a bug in moue; please report it "
                                       "with the command line; MOUE_DEBUG=1 shows the traceback)\n")


def test_without_o_the_output_takes_the_inputs_name(tmp_path):
    """Issue 34 item 5: no -o is not a usage error: the input's name with the format's ending, in the
    current folder, named by the summary line; --text and stdin have no name and say how to give one."""
    assert moue("animate", EXAMPLES / "anger.apml", "--style", "none", cwd=tmp_path) == (
        0, "", "moue animate: anger.fap: fap, 62 frames at 25 fps (2.44 s), 39 FAPs; timing builtin, language it, "
        "emotion the document's affects (anger, joy)\n")
    assert (tmp_path / "anger.fap").read_text().splitlines()[1].split() == ["2.1", "anger", "25", "62"]
    code, _, err = moue("animate", EXAMPLES / "anger.apml", "--format", "livelink", "-q", cwd=tmp_path)
    assert (code, err) == (0, "") and (tmp_path / "anger.livelink.csv").read_text().startswith("Timecode,")
    code, _, err = moue("view", EXAMPLES / "aba.tsv", cwd=tmp_path)
    assert (code, err) == (0, "moue view: aba.html: 24 frames at 25 fps (0.92 s), silent (--wav FILE gives it the "
                              "recording's audio)\n")
    assert moue("animate", "--text", "ciao", cwd=tmp_path) == (
        2, "", "moue animate: IN010 -o is needed: with --text there is no input name to take the output's from "
        "(-o FILE, or -o - for stdout)\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["aba.html", "anger.fap", "anger.livelink.csv"]


def test_help_and_docs_import_no_models():
    """Issue 34 item 7: printing help or a document imports neither pydantic nor the KB models, and reads the
    KB's emotions once (five subcommands list them)."""
    code = ("import sys; from moue.cli import main\n"
            "try:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
            "print('pydantic' in sys.modules, any(m.startswith('moue.kb.model') for m in sys.modules), "
            "file=sys.stderr)")
    for args in (["--help"], ["animate", "--help"], ["docs"], ["docs", "apml"]):
        p = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, timeout=60)
        assert p.stderr.split()[-2:] == ["False", "False"], (args, p.stderr)
    p = subprocess.run([sys.executable, "-m", "moue", "animate", "--help"], capture_output=True, text=True, timeout=60)
    assert "(this KB: neutral, joy, " in " ".join(p.stdout.split())


def test_no_import_cycle_and_the_layers_used_downward():
    """Issue 32's layering (bench/imports.py, docs/architecture.md): no two modules import each other when
    imported, and a layer uses a higher one only where docs/architecture.md says why."""
    import sys
    sys.path.insert(0, str(ROOT / "bench"))
    import imports as I
    at_import, later = I.graphs()
    assert I.cycles(at_import) == []
    up = {(m, t) for m in at_import for t in at_import[m] | later[m]
          if I.layer_of(t) < I.layer_of(m) and t != I.ROOT}
    assert up == {
        ("moue.kb.tools.schemas", "moue.io.timeline_model"),      # the JSON timeline's schema
        ("moue.kb.check.speech", "moue.speech.g2p"),              # validate runs the speech rules on the
        ("moue.kb.check.speech", "moue.speech.letters"),          # lexicon and the golden words
        ("moue.kb.check.speech", "moue.speech.lexicon"),
        ("moue.kb.check.styles", "moue.apml.vocabulary"),         # the APML tags a style may name
        ("moue.kb.check.top", "moue.apml.vocabulary"),
        ("moue.kb.check.targets", "moue.targets.names"),          # the ARKit and viseme names
        ("moue.kb.check.top", "moue.lips.registry"),              # the pass names a pipeline may list
        ("moue.io.atomic", "moue.kb.load.workspace"),             # never write inside the installed KB
    }, up

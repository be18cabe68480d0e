"""The KB workspace (issue 17): `moue init`, KB discovery, and the installed KB kept read-only; run from a
real non-editable install (a wheel in a fresh virtual environment), as a user gets it."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

GRETA = ROOT.parent / "shared" / "reference" / "greta" / "LipData.xml"


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    """A venv with moue installed from its wheel (dependencies from the running interpreter's site)."""
    d = tmp_path_factory.mktemp("venv")
    wheel_dir = d / "wheel"
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", str(ROOT), "-w", str(wheel_dir)],
                           capture_output=True, text=True, timeout=600)
    if build.returncode != 0:
        pytest.skip(f"cannot build the wheel here: {build.stderr.strip()[-200:]}")
    env_dir = d / "env"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(env_dir)], check=True, timeout=120)
    py = env_dir / "bin" / "python"
    wheel = next(wheel_dir.glob("moue-*.whl"))
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--no-deps", "--force-reinstall", str(wheel)], check=True,
                   timeout=600, capture_output=True)
    site = Path(subprocess.run([str(py), "-c", "import moue, os; print(os.path.dirname(moue.__file__))"],
                               capture_output=True, text=True, check=True).stdout.strip())
    assert (site / "_kb" / "rules").is_dir() and str(env_dir) in str(site)
    return env_dir / "bin" / "moue", site


def tree_hash(folder: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(folder.rglob("*")):
        if p.is_file() and "__pycache__" not in p.parts:
            h.update(str(p.relative_to(folder)).encode() + b"\0" + p.read_bytes())
    return h.hexdigest()


def run(venv, *args, cwd):
    env = {k: v for k, v in os.environ.items() if k != "MOUE_KB"}
    p = subprocess.run([str(venv[0]), *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env, timeout=300)
    return p.returncode, p.stdout, p.stderr


def test_init_edit_and_see_the_effect(venv, tmp_path):
    site_kb = venv[1] / "_kb"
    before = tree_hash(site_kb)
    code, _, err = run(venv, "init", "ws", "--lang", "it", cwd=tmp_path)
    assert code == 0 and err.startswith("moue init: ws: a workspace of ")
    ws = tmp_path / "ws"
    assert (ws / "moue.yaml").read_text().endswith("format: 1\nlanguages: [it]\ndefault_language: it\n")
    code, out, _ = run(venv, "phonemes", "ricordatevelo", "--why", cwd=ws)      # README: a word read wrongly
    assert out == "ricordatevelo\tr i k o r d a t e v E1 l o\trules it.g2p.c it.q.e_open_before\n"
    speech = ws / "rules/it/speech.yaml"
    speech.write_text(speech.read_text().replace("\nspellings:\n", "\nspellings:\n  mine: [ricordàtevelo]\n", 1))
    line = speech.read_text().splitlines().index("  mine: [ricordàtevelo]") + 1
    sub = ws / "rules"                                         # found from a subfolder too
    code, out, _ = run(venv, "phonemes", "ricordatevelo", "--why", cwd=sub)
    assert out == (f"ricordatevelo\tr i k o r d a1 t e v e l o\tspelling 'ricordàtevelo' (mine) "
                   f"(rules/it/speech.yaml:{line})\n")
    code, _, err = run(venv, "validate", cwd=sub)
    assert code == 0 and err.endswith(f"in the workspace {ws} (moue.yaml)\n")
    # the commands that write KB files write into the workspace ...
    assert run(venv, "kb", "derive-emotions", "--emotion", "joy", "--write", cwd=ws)[0] == 0
    assert run(venv, "schemas", cwd=ws)[0] == 0
    if GRETA.is_file():
        assert run(venv, "kb", "import-greta", GRETA, "-o", "visemes/it", cwd=ws)[0] == 0
    # ... and never into the installed package
    code, _, err = run(venv, "kb", "derive-emotions", "--emotion", "joy", "--write", cwd=tmp_path)
    assert code == 2 and err.endswith("IN001 is inside the knowledge base installed with moue, which is read-only: "
                                      "make an editable copy with `moue init DIR` and run the command there\n")
    assert run(venv, "schemas", cwd=tmp_path)[0] == 2
    code, _, err = run(venv, "validate", cwd=tmp_path)
    assert code == 0 and err.endswith("in the knowledge base shipped with moue (read-only: `moue init DIR` makes an "
                                      "editable copy)\n")
    assert tree_hash(site_kb) == before
    code, out, _ = run(venv, "docs", "workspace", cwd=tmp_path)        # the documents ship with the wheel
    assert code == 0 and out.startswith("# Knowledge-base workspaces\n")


def test_kb_env_and_bad_kb(venv, tmp_path):
    assert run(venv, "init", "w2", "--lang", "it", cwd=tmp_path)[0] == 0
    env = {**os.environ, "MOUE_KB": str(tmp_path / "w2")}
    p = subprocess.run([str(venv[0]), "validate"], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert p.returncode == 0 and p.stderr.endswith(f"in $MOUE_KB ({tmp_path / 'w2'})\n")
    code, _, err = run(venv, "validate", tmp_path / "nope", cwd=tmp_path)
    assert (code, err) == (2, f"moue validate: IN001 the folder '{tmp_path / 'nope'}' does not exist\n")
    code, _, err = run(venv, "phonemes", "ciao", "--kb", tmp_path / "nope", cwd=tmp_path)
    assert (code, err) == (2, f"--kb: IN001 the folder '{tmp_path / 'nope'}' does not exist\n")
    code, _, err = run(venv, "phonemes", "ciao", "--lang", "fi", cwd=tmp_path / "w2")
    assert code == 1 and err == "--lang: KB030 unknown language 'fi'; available: it\n"
    code, _, err = run(venv, "init", "w3", "--lang", "itt", cwd=tmp_path)
    assert code == 2 and "--lang: KB030 unknown language 'itt'; the shipped languages are cs, de, en, es, it, ja; did you mean 'it'?" \
        in err and not (tmp_path / "w3").exists()


def test_moue_test_passes_and_fails_as_it_should(kb_copy):
    from conftest import run_subprocess
    r = run_subprocess("test", kb_copy)
    assert (r.code, r.out, r.err) == (0, "", f"moue test: 361 of 361 case(s) pass in {kb_copy}\n")
    words = kb_copy / "rules/it/tests/words.tsv"
    lines = words.read_text().splitlines()
    k = next(i for i, t in enumerate(lines) if t.startswith("amore\t"))
    lines[k] = "amore\ta m o1 r e e"
    words.write_text("\n".join(lines) + "\n")
    lips = kb_copy / "rules/it/tests/lips.tsv"
    lips.write_text(lips.read_text() + "la nonna\tclosed at n\n")
    n = len(lips.read_text().splitlines())
    r = run_subprocess("test", kb_copy)
    out = r.out.splitlines()
    assert r.code == 1 and out[-1] == (f"{kb_copy}/rules/it/tests/words.tsv:{k + 1}: amore: expected "
                                       "'a m o1 r e e' got 'a m o1 r e'")
    where = f"{kb_copy}/rules/it/tests/lips.tsv:{n}: la nonna: expected /n/ "
    assert out[0].startswith(where + "closed, but its neutral targets open the lips: ULH + LLH = ")   # its targets
    assert out[1:-1] and all(line.startswith(where + "at ") and " s closed, got a lip opening of " in line
                             for line in out[1:-1])                                                 # and its frames
    assert r.err == f"moue test: 360 of 362 case(s) pass in {kb_copy}\n"


def test_the_shipped_kb_passes_its_own_cases():
    from conftest import run_subprocess
    r = run_subprocess("test")
    assert r.code == 0 and r.out == "" and r.err.startswith("moue test: 361 of 361 case(s) pass in ")


def test_init_gives_the_readme_examples(tmp_path):
    """Issue 34 item 8: a workspace holds the README's examples, so its commands work from a wheel."""
    from conftest import run_subprocess
    r = run_subprocess("init", tmp_path / "ws")
    assert r.code == 0 and "examples/" in r.err
    assert sorted(p.name for p in (tmp_path / "ws" / "examples").iterdir()) == \
        ["aba.tsv", "anger.apml", "hello.apml", "mamma.tsv"]
    r = run_subprocess("animate", "examples/anger.apml", "-o", "a.fap", cwd=tmp_path / "ws")
    assert r.code == 0 and (tmp_path / "ws" / "a.fap").is_file()


def test_init_keeps_italian_the_default_language(tmp_path):
    """`moue init DIR` (every language) made Czech, the first by name, the workspace's default: the
    paper's Italian examples were then read with Czech rules."""
    from conftest import run_subprocess
    assert run_subprocess("init", tmp_path / "ws").code == 0
    assert "default_language: it\n" in (tmp_path / "ws" / "moue.yaml").read_text()

"""Outputs lose nothing (issue 23, data loss D1-D7): the real console script in a subprocess, the exact
message and exit code, and the bytes of what was there before unchanged."""

from __future__ import annotations

import os
import resource
import shutil
import signal
import socket
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from conftest import EXAMPLES, ROOT

ANGER = EXAMPLES / "anger.apml"
HAS_FESTIVAL = shutil.which("festival") is not None
ROOT_USER = os.geteuid() == 0


def moue(*args, cwd=None, fsize=None, env=None):
    """The installed console script (as a user runs it), in a subprocess."""
    exe = shutil.which("moue") or sys.executable
    cmd = [exe] if exe.endswith("moue") else [exe, "-m", "moue"]

    def limit():
        if fsize is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
    p = subprocess.run([*cmd, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300,
                       preexec_fn=limit, env={**os.environ, **(env or {})})
    return p.returncode, p.stdout, p.stderr


def tmp_files(folder: Path) -> list[str]:
    return sorted(n for n in os.listdir(folder) if n.endswith(".tmp"))


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The .fap of anger.apml, written to a regular file."""
    d = tmp_path_factory.mktemp("ref")
    assert moue("animate", ANGER, "-o", d / "n.fap")[0] == 0
    return (d / "n.fap").read_bytes()


# -- D1: special files are written through or refused, never replaced ------------------------------------

@pytest.mark.skipif(not ROOT_USER, reason="mknod needs root")
def test_a_character_device_is_written_through_not_replaced(tmp_path):
    null = tmp_path / "n.fap"
    os.mknod(null, 0o666 | stat.S_IFCHR, os.makedev(1, 3))          # /dev/null
    assert moue("animate", ANGER, "-o", null, "-q") == (0, "", "")
    assert stat.S_ISCHR(null.lstat().st_mode) and null.lstat().st_rdev == os.makedev(1, 3)
    full = tmp_path / "full"
    os.mknod(full, 0o666 | stat.S_IFCHR, os.makedev(1, 7))          # /dev/full
    code, _, err = moue("animate", ANGER, "-o", full, "--format", "fap")
    assert (code, err) == (2, f"{full}: IN001 cannot write: No space left on device\n")
    assert stat.S_ISCHR(full.lstat().st_mode) and full.lstat().st_rdev == os.makedev(1, 7)


def test_a_fifo_is_written_through(tmp_path, reference):
    fifo = tmp_path / "n.fap"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()))
    reader.start()
    assert moue("animate", ANGER, "-o", fifo)[0] == 0
    reader.join(30)
    assert stat.S_ISFIFO(fifo.lstat().st_mode)
    assert got == [reference]


def test_a_symlink_is_followed_and_kept(tmp_path, reference):
    target = tmp_path / "n.fap"
    target.write_bytes(b"old")
    link = tmp_path / "link.fap"
    link.symlink_to("n.fap")
    assert moue("animate", ANGER, "-o", link)[0] == 0
    assert link.is_symlink() and os.readlink(link) == "n.fap"
    assert target.read_bytes().split(b"\n", 2)[2] == reference.split(b"\n", 2)[2]   # line 2 names the file


def test_a_socket_is_refused_and_left(tmp_path):
    path = tmp_path / "s.fap"
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(str(path))
    try:
        code, _, err = moue("animate", ANGER, "-o", path)
        assert (code, err) == (2, f"{path}: IN001 cannot write: exists and is not a regular file "
                                  "(left as it is)\n")
        assert stat.S_ISSOCK(path.lstat().st_mode)
    finally:
        sock.close()


def test_a_folder_as_output_is_a_located_error(tmp_path):           # C4
    for args in (("animate", ANGER, "--format", "fap"), ("curves", ROOT / "examples/aba.tsv"),
                 ("phonemes", "ciao"), ("plot", ROOT / "examples/aba.tsv")):
        out = tmp_path / "d.png" if args[0] == "plot" else tmp_path / "d"
        out.mkdir(exist_ok=True)
        code, _, err = moue(*args, "-o", out)
        assert (code, err) == (2, f"{out}: IN001 cannot write: is a folder; give a file name\n"), args


def test_a_missing_folder_is_named(tmp_path):
    code, _, err = moue("animate", ANGER, "-o", tmp_path / "nodir" / "x.fap")
    assert (code, err) == (2, f"{tmp_path / 'nodir' / 'x.fap'}: IN001 cannot write: the folder "
                              f"'{tmp_path / 'nodir'}' does not exist\n")


def test_stdout_to_a_full_disk_is_a_located_error():              # C5
    with open("/dev/full", "w") as full:
        for args in (("animate", ANGER, "-o", "-", "--format", "fap"), ("phonemes", "ciao"),
                     ("curves", ROOT / "examples/aba.tsv"), ("validate",)):
            p = subprocess.run([sys.executable, "-m", "moue", *map(str, args)], stdout=full,
                               stderr=subprocess.PIPE, text=True, timeout=120)
            assert (p.returncode, p.stderr) == (2, "<stdout>: IN001 cannot write: No space left on device\n"), args


def test_a_file_size_limit_leaves_the_old_file(tmp_path, reference):
    out = tmp_path / "n.fap"
    out.write_bytes(b"precious")
    code, _, err = moue("animate", ANGER, "-o", out, fsize=4096)
    assert (code, err) == (2, f"{out}: IN001 cannot write: File too large\n")
    assert out.read_bytes() == b"precious" and tmp_files(tmp_path) == []


# -- D2: several outputs: all or none ------------------------------------------------------------------

def test_a_bad_second_output_fails_before_the_first_is_touched(tmp_path):
    fap = tmp_path / "e.fap"
    fap.write_bytes(b"precious")
    code, _, err = moue("animate", ANGER, "--speech", "festival", "-o", fap, "--wav", tmp_path / "nodir/x.wav")
    assert (code, err) == (2, f"{tmp_path / 'nodir/x.wav'}: IN001 cannot write: the folder "
                              f"'{tmp_path / 'nodir'}' does not exist\n")
    assert fap.read_bytes() == b"precious"
    wav = tmp_path / "e.wav"
    wav.write_bytes(b"RIFF")
    code, _, err = moue("phonemes", "ciao", "--speech", "festival", "--wav", wav, "-o", tmp_path / "nodir/t.tsv")
    assert code == 2 and "does not exist" in err and wav.read_bytes() == b"RIFF"


@pytest.mark.skipif(not HAS_FESTIVAL or not ROOT_USER, reason="needs Festival (.ci/run installs it) and mknod")
def test_a_write_failing_on_the_audio_leaves_the_timeline(tmp_path):
    fap, wav = tmp_path / "e.fap", tmp_path / "e.wav"
    fap.write_bytes(b"precious")
    os.mknod(wav, 0o666 | stat.S_IFCHR, os.makedev(1, 7))           # /dev/full: fails when written
    code, _, err = moue("animate", ANGER, "--speech", "festival", "-o", fap, "--wav", wav)
    assert (code, err) == (2, f"{wav}: IN001 cannot write: No space left on device\n")
    assert fap.read_bytes() == b"precious" and tmp_files(tmp_path) == []


# -- D3: an output is never an input or another output --------------------------------------------------

def test_an_output_that_is_an_input_is_refused(tmp_path):
    doc = tmp_path / "s.apml"
    shutil.copy(ANGER, doc)
    before = doc.read_bytes()
    code, _, err = moue("animate", doc, "-o", doc, "--format", "fap")
    assert (code, err) == (2, f"{doc}: IN001 is also an input of this run ({doc}); write to another file\n")
    hard = tmp_path / "hard.fap"
    os.link(doc, hard)                                   # the same file under another name
    code, _, err = moue("animate", doc, "-o", hard)
    assert code == 2 and "is also an input of this run" in err
    tsv = tmp_path / "s.tsv"
    shutil.copy(ROOT / "examples/aba.tsv", tsv)
    code, _, err = moue("curves", tsv, "-o", tsv)
    assert (code, err) == (2, f"{tsv}: IN001 is also an input of this run ({tsv}); write to another file\n")
    assert doc.read_bytes() == before and tsv.read_bytes() == (ROOT / "examples/aba.tsv").read_bytes()


def test_two_outputs_on_one_file_are_refused(tmp_path):
    fap = tmp_path / "s.fap"
    fap.write_bytes(b"precious")
    code, _, err = moue("animate", ANGER, "--speech", "festival", "-o", fap, "--wav", fap)
    assert (code, err) == (2, f"{fap}: IN001 is also the output {fap}; give each output its own file\n")
    assert fap.read_bytes() == b"precious"


# -- D4-D6: knowledge-base writers ---------------------------------------------------------------------

def test_kb_new_does_not_replace_a_users_files_without_force(tmp_path):
    kb = tmp_path / "KB"
    assert moue("kb", "new", "fr", "-o", kb)[0] == 0
    mine = kb / "rules/fr/speech.yaml"
    mine.write_text(mine.read_text() + "# my edit\n")
    edited = mine.read_bytes()
    (kb / "rules/fr/language.yaml").unlink()
    code, _, err = moue("kb", "new", "fr", "-o", kb)
    assert (code, err) == (2, f"{kb}: IN001 7 file(s) of the new KB exist already (rules/fr/visemes-from-it.yaml, "
                              "rules/fr/coarticulation.yaml, rules/fr/consonant-groups.yaml and 4 more); nothing "
                              "written: choose another folder or language id, or --force to replace them\n")
    assert mine.read_bytes() == edited and not (kb / "rules/fr/language.yaml").exists()
    assert moue("kb", "new", "fr", "-o", kb, "--force")[0] == 0
    assert mine.read_bytes() != edited and (kb / "rules/fr/language.yaml").is_file()


def test_kb_new_on_a_full_disk_leaves_no_partial_tree(tmp_path):
    kb = tmp_path / "KB"
    code, _, err = moue("kb", "new", "fr", "-o", kb, fsize=50_000)      # the lexicon import rules fit, tables not
    assert code == 2 and err.endswith("IN001 cannot write: File too large\n") and err.count("\n") == 1
    assert not kb.exists()


def test_import_greta_of_a_file_without_visemes_writes_nothing(kb_copy):
    table = kb_copy / "visemes/it/neutral.yaml"
    before = table.read_bytes()
    code, _, err = moue("kb", "import-greta", ANGER, "-o", kb_copy / "visemes/it", "--kb", kb_copy)
    assert (code, err) == (1, f"{ANGER}: IN002 no viseme of the 'it' inventory found (expected Greta's "
                              "LipData.xml: <vowel>/<consonant> elements with <target>s); nothing written\n")
    assert table.read_bytes() == before


def test_import_greta_actions_of_lipdata_writes_nothing(tmp_path):          # U6
    out = tmp_path / "actions.yaml"
    lipdata = tmp_path / "LipData.xml"           # the shape of Greta's LipData.xml: visemes, no action units
    lipdata.write_text('<lipdata>\n<vowel name="a">\n<consonant name="b">\n<target name="ULO" apex="1" '
                       'middle="1" apextime="0.5"/>\n</consonant>\n</vowel>\n</lipdata>\n')
    code, _, err = moue("kb", "import-greta-actions", lipdata, "-o", out)
    assert (code, err) == (1, f"{lipdata}: IN002 no action unit found (expected Greta's aulibrary.xml: "
                              "<actiondeclaration> elements with <fap num= value=>); nothing written\n")
    assert not out.exists()


def test_derive_emotions_unknown_emotion_is_an_error(kb_copy):             # U6
    code, _, err = moue("kb", "derive-emotions", "--emotion", "rage", "--kb", kb_copy)
    assert (code, err) == (2, "--emotion: IN010 rules/derive-emotions.yaml derives no emotion 'rage' (it derives "
                              "joy, surprise, fear, anger, disgust, sadness); did you mean 'anger'?\n")


def test_derive_emotions_commits_every_table_or_none(kb_copy):
    assert moue("kb", "derive-emotions", "--kb", kb_copy, "--write")[0] == 0       # the tables, to edit
    rules = kb_copy / "rules/derive-emotions.yaml"
    rules.write_text(rules.read_text().replace("scale: 0.8", "scale: 0.7", 1))    # the tables change
    tables = {p.name: p.read_bytes() for p in (kb_copy / "visemes/it").glob("*.yaml")}
    sizes = sorted(len(b) for n, b in tables.items() if n != "neutral.yaml")
    assert len(tables["joy.yaml"]) < sizes[-1]          # joy (written first) fits, the largest does not
    limit = (sizes[-2] + sizes[-1]) // 2
    code, _, err = moue("kb", "derive-emotions", "--kb", kb_copy, "--write", fsize=limit)
    assert code == 2 and err.endswith("IN001 cannot write: File too large\n") and err.count("\n") == 1
    assert {p.name: p.read_bytes() for p in (kb_copy / "visemes/it").glob("*.yaml")} == tables
    assert tmp_files(kb_copy / "visemes/it") == []
    assert moue("kb", "derive-emotions", "--kb", kb_copy, "--write")[0] == 0
    assert (kb_copy / "visemes/it/joy.yaml").read_bytes() != tables["joy.yaml"]


def test_schemas_dir_that_is_a_file_is_a_located_error(tmp_path):        # C10
    f = tmp_path / "x.apml"
    f.write_text("x")
    code, _, err = moue("schemas", "--dir", f)
    assert (code, err) == (2, f"{f}: IN001 cannot write the schemas: exists and is not a folder\n")


# -- D7: a damaged cache entry is a miss, never a changed animation ------------------------------------

def test_cache_entries_reject_every_flipped_bit():
    from moue.cachedir import seal, unseal
    blob = (ROOT / "rules/qualifiers.yaml").read_bytes()[:300]
    sealed = seal(blob)
    assert unseal(sealed) == blob
    for i in range(len(sealed)):
        for bit in (0, 3, 7):
            damaged = bytearray(sealed)
            damaged[i] ^= 1 << bit
            assert unseal(bytes(damaged)) is None
    assert unseal(sealed[:10]) is None


def test_flipped_bits_in_the_caches_do_not_change_the_animation(tmp_path, reference):
    cache = tmp_path / "cache"
    env = {"MOUE_CACHE_DIR": str(cache)}
    assert moue("animate", ANGER, "-o", tmp_path / "n.fap", env=env)[0] == 0      # fills both caches
    files = sorted(p for p in cache.rglob("*") if p.is_file() and not p.name.startswith("."))
    assert any(p.parent.name == "kb" for p in files) and any(p.parent.name == "yaml" for p in files)
    for k, p in enumerate([f for f in files if f.parent.name == "kb"] + files[:6]):
        raw = bytearray(p.read_bytes())
        raw[(len(raw) * (k + 1)) // 9] ^= 0x10
        p.write_bytes(bytes(raw))
    assert moue("animate", ANGER, "-o", tmp_path / "n.fap", env=env)[0] == 0
    assert (tmp_path / "n.fap").read_bytes() == reference


# -- killed runs leave no temporary files ----------------------------------------------------------------

def test_stale_temporaries_of_dead_runs_are_swept(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                          text=True).stdout.strip()
    stale = tmp_path / f".n.fap.abc_12.moue{dead}.tmp"
    stale.write_bytes(b"x" * 1000)
    mine = tmp_path / f".n.fap.def_34.moue{os.getpid()}.tmp"        # a live process's: kept
    mine.write_bytes(b"y")
    other = tmp_path / ".n.fap.notmoue.tmp"                          # not moue's naming: kept
    other.write_bytes(b"z")
    assert moue("animate", ANGER, "-o", tmp_path / "n.fap")[0] == 0
    assert tmp_files(tmp_path) == sorted([mine.name, other.name])


@pytest.mark.skipif(not HAS_FESTIVAL, reason="needs Festival (.ci/run installs it)")
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP, signal.SIGINT])
def test_signals_remove_what_was_staged(tmp_path, sig):
    fap, fifo = tmp_path / "e.fap", tmp_path / "e.wav"
    fap.write_bytes(b"precious")
    os.mkfifo(fifo)            # the audio is written through the FIFO, which blocks: the .fap is staged by then
    exe = shutil.which("moue")
    cmd = [exe] if exe else [sys.executable, "-m", "moue"]
    proc = subprocess.Popen([*cmd, "animate", str(ANGER), "--speech", "festival", "-o", str(fap), "--wav", str(fifo)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 120
    while not tmp_files(tmp_path) and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    assert tmp_files(tmp_path) != []
    proc.send_signal(sig)
    assert proc.wait(30) == 128 + sig              # 143, 129, 130: the exit codes docs/errors.md lists
    assert tmp_files(tmp_path) == [] and fap.read_bytes() == b"precious"


def test_moue_processes_keep_freed_memory_on_glibc():
    """The command and batch workers fix glibc's thresholds (moue/heap.py; bench/pipeline.py measures
    the effect): on this Debian machine mallopt must accept both, and a second call changes nothing."""
    import os
    from moue.heap import keep_freed_memory
    glibc = (os.confstr("CS_GNU_LIBC_VERSION") or "").startswith("glibc")
    assert keep_freed_memory() is glibc and keep_freed_memory() is glibc


def test_stdout_without_a_format_is_a_fap_stream():
    p = subprocess.run([sys.executable, "-m", "moue", "animate", "--text", "ciao", "-o", "-", "-q"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and p.stdout.splitlines()[1].startswith("2.1 ") and p.stderr == ""

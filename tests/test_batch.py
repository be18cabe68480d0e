"""`moue batch` (issue 20): a mixed manifest, located failures, byte-identical outputs, -j 1 = -j 2,
resuming after a kill, the Ray backend on a local Ray instance; and the Python API."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import EXAMPLES, run_subprocess

TEXTS = ["la mamma mostra il quadro", "il gatto dorme sul divano", "domani andiamo al mare", "papà beve il caffè",
         "la bambina gioca in giardino"]
EMOTIONS = ["", "joy", "anger", "sadness", "surprise", "fear", "disgust"]


def manifest(tmp_path, n_apml=20, n_text=20):
    """~50 items: APML documents, texts with emotions, timing files, a broken document, an unknown emotion."""
    rows = ["id,input,text,timing,emotion,format"]
    src = (EXAMPLES / "anger.apml").read_text()
    for i in range(n_apml):
        doc = tmp_path / f"d{i}.apml"
        doc.write_text(src.replace('affect="joy"', f'affect="{["joy", "sadness", "surprise"][i % 3]}"'))
        formats = "fap" if i % 2 else '"fap,livelink"'
        rows.append(f"d{i},{doc.name},,,,{formats}")
    for i in range(n_text):
        rows.append(f"t{i},,{TEXTS[i % len(TEXTS)]},,{EMOTIONS[i % len(EMOTIONS)]},{'json' if i % 3 == 0 else 'fap'}")
    for i, name in enumerate(["aba.tsv", "mamma.tsv"] * 3):
        rows.append(f"m{i},,,{EXAMPLES / name},,fap")
    (tmp_path / "broken.apml").write_text("<apml><theme>la mamma</them></apml>")
    rows.append("broken,broken.apml,,,,fap")
    rows.append("rage,,la mamma,,rage,fap")
    path = tmp_path / "m.csv"
    path.write_text("\n".join(rows) + "\n")
    return path


def report(out):
    return [json.loads(line) for line in (out / "report.jsonl").read_text().splitlines()]


def files(out):
    return {p.name: p.read_bytes() for p in sorted(out.iterdir()) if p.is_file() and p.name != "report.jsonl"}


def test_a_mixed_manifest_in_parallel_and_in_one_process(tmp_path):
    m = manifest(tmp_path)
    r2 = run_subprocess("batch", m, "-o", tmp_path / "o2", "-j", "2", timeout=600)
    assert r2.code == 1, r2.err                                   # two items fail, the rest succeed
    rep = report(tmp_path / "o2")
    assert len(rep) == 48 and [r["id"] for r in rep][:3] == ["d0", "d1", "d2"]          # manifest order
    failed = {r["id"]: r["error"] for r in rep if r["status"] == "failed"}
    assert set(failed) == {"broken", "rage"}
    assert failed["broken"].startswith(f"{tmp_path / 'broken.apml'}:1:") and " IN00" in failed["broken"]
    assert failed["rage"] == (f"{m}:49:1: IN010 emotion: unknown emotion 'rage'; did you mean 'anger'?; available: "
                              + failed["rage"].split("available: ")[1])
    assert sum(r["status"] == "ok" for r in rep) == 46
    assert "46 done, 0 already done, 2 failed" in r2.err and "broken: " in r2.err
    r1 = run_subprocess("batch", m, "-o", tmp_path / "o1", "-j", "1", timeout=600)
    assert r1.code == 1
    assert files(tmp_path / "o1") == files(tmp_path / "o2")       # -j 1 and -j 2: the same bytes
    out = files(tmp_path / "o2")
    assert len([n for n in out if n.endswith(".fap")]) == 46 - 7 and "d0.livelink.csv" in out and "t0.json" in out
    # byte for byte what single runs write (a single run named like the item)
    single = tmp_path / "single"
    single.mkdir()
    for item, args in (("d0", [tmp_path / "d0.apml"]), ("t1", ["--text", TEXTS[1], "--emotion", "joy"]),
                       ("m0", ["--timing", EXAMPLES / "aba.tsv"])):
        assert run_subprocess("animate", *args, "-o", single / f"{item}.fap", "-q").code == 0
        assert (single / f"{item}.fap").read_bytes() == out[f"{item}.fap"], item
    assert run_subprocess("animate", tmp_path / "d0.apml", "-o", single / "d0.csv", "--format", "livelink").code == 0
    assert (single / "d0.csv").read_bytes() == out["d0.livelink.csv"]


def test_a_killed_batch_resumes_where_it_stopped(tmp_path):
    m = manifest(tmp_path, n_apml=12, n_text=12)
    out = tmp_path / "o"
    proc = subprocess.Popen([sys.executable, "-m", "moue", "batch", str(m), "-o", str(out), "-j", "1"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    state = out / ".moue-batch"
    deadline = time.time() + 120
    while time.time() < deadline and (not state.is_dir() or len(list(state.glob("*.json"))) < 5):
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done_before = {p.stem for p in state.glob("*.json")}
    assert 5 <= len(done_before) < 30
    r = run_subprocess("batch", m, "-o", out, "-j", "2", timeout=600)
    rep = {x["id"]: x["status"] for x in report(out)}
    assert {i for i, s in rep.items() if s == "skipped"} >= done_before - {"broken", "rage"}
    assert sum(s == "ok" for s in rep.values()) + sum(s == "skipped" for s in rep.values()) == len(rep) - 2
    fresh = tmp_path / "fresh"
    assert run_subprocess("batch", m, "-o", fresh, "-j", "2", timeout=600).code == 1
    assert files(out) == files(fresh) and r.code == 1
    # a KB edit (here: a changed input) reruns what it changes
    (tmp_path / "d0.apml").write_text((tmp_path / "d0.apml").read_text().replace("bello", "bellissimo"))
    run_subprocess("batch", m, "-o", out, "-j", "1", timeout=600)
    rep = {x["id"]: x["status"] for x in report(out)}
    assert rep["d0"] == "ok" and rep["d1"] == "skipped"


def _listening() -> set[tuple[str, int]]:
    """(address, port) of every TCP socket of this network namespace in the LISTEN state (/proc/net/tcp6 too)."""
    out = set()
    for name in ("tcp", "tcp6"):
        for line in open(f"/proc/net/{name}").read().splitlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            if state == "0A":
                host, port = local.split(":")
                out.add((host, int(port, 16)))
    return out


def test_the_ray_backend_writes_the_same_bytes(tmp_path):
    pytest.importorskip("ray", reason="the Ray backend needs pip install 'moue[ray]' (the test extra has it)")
    m = tmp_path / "m.jsonl"
    items = [{"id": "a", "input": str(EXAMPLES / "anger.apml"), "format": ["fap", "rhubarb"]},
             {"id": "b", "text": TEXTS[0], "emotion": "joy"},
             {"id": "c", "timing": str(EXAMPLES / "mamma.tsv"), "format": "json"},
             {"id": "d", "text": "la mamma", "emotion": "rage"}]
    m.write_text("".join(json.dumps(i) + "\n" for i in items))
    env_free = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}
    before = _listening()
    proc = subprocess.Popen([sys.executable, "-m", "moue", "batch", str(m), "-o", str(tmp_path / "r"), "--backend",
                             "ray"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env_free)
    seen = set()
    while proc.poll() is None:                  # every socket this machine listens on while the batch runs
        seen |= _listening() - before
        time.sleep(0.1)
    _, err = proc.communicate(timeout=600)
    pool = run_subprocess("batch", m, "-o", tmp_path / "p", "-j", "2", timeout=600)
    assert proc.returncode == pool.code == 1, err
    # the local Ray instance runs in a network of its own (issue 29, SEC6): gcs_server, raylet and the
    # workers listen on nothing this machine's network can reach (without it: every interface)
    assert seen == set() and "warning" not in err, (seen, err)
    assert files(tmp_path / "r") == files(tmp_path / "p") and len(files(tmp_path / "r")) == 4
    assert [x["status"] for x in report(tmp_path / "r")] == ["ok", "ok", "ok", "failed"]


def test_bad_manifests_are_located_errors(tmp_path):
    m = tmp_path / "m.csv"
    m.write_text("id,inptu\nx,a.apml\n")
    r = run_subprocess("batch", m, "-o", tmp_path / "o")
    assert r.code == 1 and r.err == (f"{m}:1:1: IN002 unknown column 'inptu'; did you mean 'input'?; the columns "
                                     "are id, input, text, timing, lang, speech, emotion, lip_emotion, intensity, "
                                     "tension, articulation, rate, fps, format, wav, style, seed\n")
    m.write_text('{"id": "x", "text": "ciao"}\n{"id": "x", "text": "ciao"}\n')
    m2 = tmp_path / "m.jsonl"
    m.rename(m2)
    r = run_subprocess("batch", m2, "-o", tmp_path / "o")
    assert r.code == 1 and r.err == f"{m2}:2:1: IN002 the id 'x' is also item 1's (ids name the outputs)\n"
    assert not (tmp_path / "o").exists()


def test_the_python_api_is_the_cli(tmp_path):
    import moue
    kb = moue.load_kb()
    a = moue.animate(EXAMPLES / "anger.apml", kb=kb)
    a.write(tmp_path / "api.fap")
    assert run_subprocess("animate", EXAMPLES / "anger.apml", "-o", tmp_path / "cli.fap").code == 0
    api, cli = (tmp_path / "api.fap").read_bytes(), (tmp_path / "cli.fap").read_bytes()
    assert api.replace(b"2.1 api ", b"2.1 cli ") == cli
    b = moue.animate(text="la mamma mostra il quadro", emotion="joy", intensity=0.5)
    assert b.table.n_frames > 20 and json.loads(b.data("json"))["fps"] == 25
    assert b.data("rhubarb").startswith("{")
    for fmt, kind in (("json", str), ("csv", str), ("fap", bytes)):       # the formats' own types, whole
        assert isinstance(b.data(fmt), kind), fmt
    a.write(tmp_path / "api.json")
    assert run_subprocess("animate", EXAMPLES / "anger.apml", "-o", tmp_path / "cli.json").code == 0
    assert (tmp_path / "api.json").read_bytes() == (tmp_path / "cli.json").read_bytes()
    with pytest.raises(moue.errors.MoueError) as exc:
        moue.animate(text="ciao", emotion="rage")
    assert "unknown emotion 'rage'" in exc.value.problems[0].render()


def test_style_and_seed_per_item(tmp_path):
    """A manifest's style and seed columns give what the API gives with the same options; a seed that is
    not a whole number is a located error."""
    import moue
    m = tmp_path / "m.jsonl"
    m.write_text(json.dumps({"id": "a", "input": str(EXAMPLES / "anger.apml"), "style": "engaged", "seed": 4})
                 + "\n" + json.dumps({"id": "b", "input": str(EXAMPLES / "anger.apml"), "seed": "4"}) + "\n")
    r = run_subprocess("batch", m, "-o", tmp_path / "o", "-j", "1", "-q")
    assert r.code == 0, r.err
    a = moue.animate(EXAMPLES / "anger.apml", style="engaged", seed=4).data("fap", name="a")
    b = moue.animate(EXAMPLES / "anger.apml", seed=4).data("fap", name="b")
    assert (tmp_path / "o" / "a.fap").read_bytes() == a and (tmp_path / "o" / "b.fap").read_bytes() == b
    assert a != b
    m.write_text(json.dumps({"id": "c", "text": "ciao", "seed": 1.5}) + "\n")
    r = run_subprocess("batch", m, "-o", tmp_path / "o2")
    assert r.code == 1 and r.err == f"{m}:1:1: IN002 seed: not a whole number: 1.5\n"


def test_a_finished_batch_reruns_without_starting_a_worker(tmp_path, monkeypatch):
    """Issue 32 item 8: the items already done are found before any worker starts: a rerun of a finished
    batch starts no pool (the backends are made to fail if they are reached) and reports them skipped."""
    from moue import batch
    from moue.kb.load.kbase import default_kb_dir
    m = tmp_path / "m.csv"
    m.write_text("id,text,format\na,la mamma,fap\nb,il papà,json\n")
    items = batch.read_manifest(str(m))
    out = tmp_path / "o"
    first = batch.run(items, out, default_kb_dir(), jobs=2, progress=False)
    assert [r["status"] for r in first] == ["ok", "ok"]

    def no_worker(*a, **k):
        raise AssertionError("a worker was started for items already done")
    monkeypatch.setattr(batch, "_run_pool", no_worker)
    monkeypatch.setattr(batch, "_init_worker", no_worker)
    again = batch.run(batch.read_manifest(str(m)), out, default_kb_dir(), jobs=2, progress=False)
    assert [(r["id"], r["status"]) for r in again] == [("a", "skipped"), ("b", "skipped")]
    (out / "b.json").unlink()                                      # one output lost: that item alone reruns
    monkeypatch.undo()
    third = batch.run(batch.read_manifest(str(m)), out, default_kb_dir(), jobs=2, progress=False)
    assert [(r["id"], r["status"]) for r in third] == [("a", "skipped"), ("b", "ok")]

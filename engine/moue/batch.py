"""`moue batch MANIFEST -o OUT_DIR`: many animations at once (docs/batch.md).

The manifest is a CSV or JSONL file of items (an input file or a text, and per-item options), or a
folder / a glob of input files. Each item is one `moue animate` run (moue.api's Job, the CLI's own
code) writing OUT_DIR/<id>.<ext> per format, all or none. Items run in worker processes that load the
KB once (`-j N`), or as Ray tasks (`--backend ray`); either way the same function, `run_item`, runs.

Resumable: next to its outputs an item leaves OUT_DIR/.moue-batch/<id>.json with a key over its input
bytes, its options, the KB's files and moue's version; a rerun skips an item whose key matches and
whose outputs exist. One failing item never stops the others; the report (OUT_DIR/report.jsonl, one
line per item in manifest order: id, status, error `file:line:col: ...`, outputs, seconds) is written
at the end, and the exit code is 0 only if every item succeeded (or was already done).
"""

from __future__ import annotations

import csv
import glob
import hashlib
import io
import json
import os
import time
from pathlib import Path
from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean

#: manifest columns -> type; "format" is a list (comma-separated in CSV)
FIELDS = {"id": str, "input": str, "text": str, "timing": str, "lang": str, "speech": str, "emotion": str,
          "lip_emotion": str, "intensity": float, "tension": str, "articulation": str, "rate": float,
          "fps": float, "format": list, "wav": bool, "style": str, "seed": int}
INPUT_SUFFIXES = (".apml", ".xml", ".txt")
from moue.speech.timing import TIMED as TIMING_SUFFIXES  # noqa: E402  (one list of timing suffixes)
from moue.targets.formats import EXTENSION  # noqa: E402  (format -> file name ending)
STATE = ".moue-batch"


# -- the manifest ------------------------------------------------------------------------------------
def read_manifest(spec: str) -> list[dict]:
    """Items of a CSV/JSONL manifest, a folder or a glob: dicts of FIELDS, paths made absolute."""
    path = Path(spec)
    if path.is_dir() or any(c in spec for c in "*?["):
        files = sorted(p for p in (path.iterdir() if path.is_dir() else map(Path, glob.glob(spec)))
                       if p.is_file() and p.suffix.lower() in INPUT_SUFFIXES + TIMING_SUFFIXES)
        if not files:
            raise MoueError(Problem(spec, NOWHERE, 0, "IN001", "no input files (.apml .xml .txt .TextGrid .pho .lab .tsv)"))
        items = [{"input" if p.suffix.lower() in INPUT_SUFFIXES else "timing": str(p.resolve()), "_line": 1}
                 for p in files]
        base = None
    elif not path.is_file():
        raise MoueError(Problem(spec, NOWHERE, 0, "IN001", "no such manifest file or folder"))
    else:
        suffix = path.suffix.lower()
        if suffix in INPUT_SUFFIXES + TIMING_SUFFIXES:
            # `moue batch one.apml`: a document, not a list of them (its XML is no CSV header: UN15)
            raise MoueError(Problem(spec, NOWHERE, 0, "IN010", f"a manifest is a .csv or .jsonl list of items (or a "
                                    f"folder, or a glob); for one {suffix} document use moue animate"), exit_code=2)
        from moue.limits import read_bounded
        raw = read_bounded(path, spec)
        if raw.startswith(b"\xef\xbb\xbf"):           # the UTF-8 BOM Excel writes (UN4)
            raw = raw[3:]
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = raw[:exc.start].count(b"\n") + 1
            what = ("UTF-16 (save it as UTF-8)" if raw[:2] in (b"\xff\xfe", b"\xfe\xff") else
                    "not UTF-8 (save it as UTF-8; Latin-1 and other encodings are not read)")
            raise MoueError(Problem(spec, line, 1, "IN002", f"the manifest is {what}")) from None
        items = _jsonl(text, spec) if suffix in (".jsonl", ".ndjson") else _csv(text, spec)
        base = path.resolve().parent
    seen: dict[str, int] = {}
    for item in items:
        _check(item, spec, base)
        item["_where"] = spec
        if item["id"] in seen:
            raise MoueError(Problem(spec, item["_line"], 1, "IN002", f"the id '{item['id']}' is also item "
                                    f"{seen[item['id']]}'s (ids name the outputs)"))
        seen[item["id"]] = item["_line"]
    return items


def _jsonl(text: str, spec: str) -> list[dict]:
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as exc:
            raise MoueError(Problem(spec, n, exc.colno, "IN002", f"not JSON: {exc.msg}")) from None
        except RecursionError:
            raise MoueError(Problem(spec, n, 1, "IN002", "not an item: nested too deep")) from None
        if not isinstance(obj, dict):
            raise MoueError(Problem(spec, n, 1, "IN002", "each line is a JSON object"))
        obj["_line"] = n
        out.append(obj)
    return out


def _csv(text: str, spec: str) -> list[dict]:
    reader = csv.reader(io.StringIO(text))
    rows = []                                      # (file line where the row starts, cells)
    try:
        while True:
            start = reader.line_num + 1
            try:
                row = next(reader)
            except StopIteration:
                break
            rows.append((start, row))
    except csv.Error as exc:                       # a cell over the csv module's limit, a NUL, ...
        raise MoueError(Problem(spec, reader.line_num, 1, "IN002", f"not a CSV row: {exc}")) from None
    if not rows:
        raise MoueError(Problem(spec, NOWHERE, 0, "IN001", "an empty manifest"))
    head = [h.strip() for h in rows[0][1]]
    for i, h in enumerate(head):
        if h not in FIELDS:
            raise MoueError(Problem(spec, 1, 1, "IN002", f"unknown column '{h}'" + did_you_mean(h, FIELDS)
                                    + f"; the columns are {', '.join(FIELDS)}"))
        if h in head[:i]:
            raise MoueError(Problem(spec, 1, 1, "IN002", f"the column '{h}' appears twice"))
    out = []
    for n, row in rows[1:]:                       # n: the row's own line in the file (UN3)
        if not any(c.strip() for c in row):
            continue
        if len(row) != len(head):
            raise MoueError(Problem(spec, n, 1, "IN002", f"{len(row)} cells, the header has {len(head)}"))
        item = {h: c.strip() for h, c in zip(head, row) if c.strip()}
        if "format" in item:
            item["format"] = [f.strip() for f in item["format"].split(",") if f.strip()]
        item["_line"] = n
        out.append(item)
    return out


def _check(item: dict, spec: str, base: Optional[Path]) -> None:
    line = item["_line"]
    for k, v in list(item.items()):
        if k.startswith("_"):
            continue
        if k not in FIELDS:
            raise MoueError(Problem(spec, line, 1, "IN002", f"unknown field '{k}'" + did_you_mean(k, FIELDS)))
        want = FIELDS[k]
        try:
            if want is float:
                item[k] = float(v)
            elif want is int:
                if isinstance(v, bool) or (isinstance(v, float) and not v.is_integer()):
                    raise ValueError(v)
                item[k] = int(v)
            elif want is bool:
                item[k] = v if isinstance(v, bool) else str(v).lower() in ("1", "true", "yes")
            elif want is list:
                if not isinstance(v, (str, list)) or any(not isinstance(x, str) for x in (v if isinstance(v, list) else [])):
                    raise TypeError(v)
                item[k] = [v] if isinstance(v, str) else list(v)
            else:
                if not isinstance(v, str):          # text: null spoke "None", a list its repr (UN11)
                    raise TypeError(v)
                item[k] = v
        except (TypeError, ValueError, OverflowError):
            kind = {float: "number", int: "whole number", bool: "boolean", list: "text or a list of texts",
                    str: "text"}[want]
            raise MoueError(Problem(spec, line, 1, "IN002", f"{k}: not a {kind}: {json.dumps(v)[:40]}")) from None
    sources = [k for k in ("input", "text", "timing") if k in item]
    if len(sources) != 1:
        raise MoueError(Problem(spec, line, 1, "IN002", "each item has one of input, text or timing"))
    for k in ("input", "timing"):
        if k in item and base is not None and not Path(item[k]).is_absolute():
            item[k] = str((base / item[k]).resolve())
        if k in item and not Path(item[k]).is_file():       # located here, not an internal error later (CR5)
            why = "is a folder" if Path(item[k]).is_dir() else "does not exist"
            raise MoueError(Problem(spec, line, 1, "IN001", f"{k}: the file '{item[k]}' {why}"))
    for f in item.get("format", []):
        if f not in EXTENSION:
            raise MoueError(Problem(spec, line, 1, "IN002", f"unknown format '{f}'" + did_you_mean(f, EXTENSION)))
    if "id" not in item:
        item["id"] = Path(item.get("input") or item.get("timing")).stem if "text" not in item else f"item{line}"
    ident = item["id"]
    if (not ident or "/" in ident or ident.startswith(".") or not ident.isprintable()
            or len(ident.encode("utf-8")) > 200):
        raise MoueError(Problem(spec, line, 1, "IN002", f"the id {ident[:60]!r} cannot name a file (printable "
                                "text, no '/', not starting with '.', at most 200 bytes)"))


def files_read(item: dict) -> list[tuple[str, str]]:
    """(field, path) of every file an item reads: its input or timing, and its style when that is a
    .yaml file rather than a style of the KB."""
    return [(k, item[k]) for k in ("input", "timing", "style")
            if k in item and (k != "style" or Path(item[k]).suffix.lower() in (".yaml", ".yml"))]


def check_outputs(items: list[dict], out_dir: Path, manifest: Optional[str] = None) -> None:
    """Before any work: no two items (or formats) write one file, and no output is a file the batch reads
    (an item's input, timing or style, the manifest) or the report (issue 29, DL2 and DL4). Located at
    the manifest line of the item that would write it."""
    def real(p) -> str:
        return os.path.realpath(p)
    report = real(out_dir / "report.jsonl")
    read: dict[str, str] = {}
    if manifest is not None and Path(manifest).is_file():
        read[real(manifest)] = "the manifest"
    for item in items:
        for k, path in files_read(item):
            read.setdefault(real(path), f"the {k} of item '{item['id']}'")
    if report in read:
        raise MoueError(Problem(str(out_dir / "report.jsonl"), NOWHERE, 0, "IN001", f"the report would overwrite "
                                f"{read[report]}; choose another -o"), exit_code=2)
    written: dict[str, str] = {report: "the report"}
    for item in items:
        for fmt, path in outputs_of(item, out_dir).items():
            key = real(path)
            what = f"the {fmt} output of item '{item['id']}'"
            clash = read.get(key) or written.get(key)
            if clash is not None:
                raise MoueError(Problem(item.get("_where", manifest or "<manifest>"), item["_line"], 1, "IN001",
                                        f"{path.name}: {what} is also {clash}; give the item another id"),
                                exit_code=2)
            written[key] = what


# -- one item (the same function for every backend) ------------------------------------------------------
def kb_hash(root: Path) -> str:
    """A digest of the KB's files (an edit reruns the items it may change)."""
    h = hashlib.sha256()
    for top in ("rules", "expressions", "visemes"):
        for f in sorted((Path(root) / top).rglob("*")):
            if f.is_file() and "__pycache__" not in f.parts:
                h.update(str(f.relative_to(root)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def outputs_of(item: dict, out_dir: Path) -> dict[str, Path]:
    formats = item.get("format") or ["fap"]
    out = {f: out_dir / (item["id"] + EXTENSION[f]) for f in formats}
    if item.get("wav"):
        out["wav"] = out_dir / (item["id"] + ".wav")
    return out


def _key(item: dict, kbh: str) -> str:
    from moue import __version__
    h = hashlib.sha256()
    opts = {k: v for k, v in item.items() if not k.startswith("_")}
    h.update(json.dumps(opts, sort_keys=True).encode() + kbh.encode() + __version__.encode())
    from moue.limits import read_bounded
    for k, path in files_read(item):
        # every file the item reads, by the same bounded reader the run uses (a device is never read
        # forever); a style file's bytes too, so an edited style reruns its items (issue 29, RES3, UN12)
        h.update(k.encode() + b"\0" + read_bounded(path, path))
    return h.hexdigest()


def run_item(item: dict, out_dir: str, kb_root: str, kbh: str) -> dict:
    """Animate one item and write its outputs (all or none) and its state; never raises."""
    t0 = time.perf_counter()
    out_dir = Path(out_dir)
    outs = outputs_of(item, out_dir)
    report = {"id": item["id"], "line": item["_line"], "outputs": [str(p) for p in outs.values()]}
    state = out_dir / STATE / f"{item['id']}.json"
    try:
        key = _key(item, kbh)
        if _is_done(outs, state, key):
            return {**report, "status": "skipped", "seconds": round(time.perf_counter() - t0, 4)}
        _animate_item(item, outs, Path(kb_root), key, state)
        status, error = "ok", None
    except MoueError as exc:
        status, error = "failed", " / ".join(_located(p, item) for p in exc.problems)
    except Exception as exc:               # a bug in moue: reported, the batch goes on
        status, error = "failed", f"internal error: {type(exc).__name__}: {exc}"
    out = {**report, "status": status, "seconds": round(time.perf_counter() - t0, 4)}
    if error:
        out["error"] = error
    return out


def _is_done(outs: dict, state: Path, key: str) -> bool:
    """Whether an item's outputs exist and its state file records the same key (inputs, options, KB)."""
    if not (state.is_file() and all(p.is_file() for p in outs.values())):
        return False
    try:
        return json.loads(state.read_text()).get("key") == key
    except (OSError, ValueError):
        return False                      # a damaged state file: redo the item


def skipped_before_start(items: list[dict], out_dir: Path, kbh: str) -> dict[int, dict]:
    """The items already done, found in this process before any worker starts (issue 32 item 8: a rerun
    of a finished batch started the pool, 4 s for two skipped items). An item whose check fails (an
    unreadable input) is left to its worker, which reports it."""
    done = {}
    for i, item in enumerate(items):
        t0 = time.perf_counter()
        outs = outputs_of(item, out_dir)
        try:
            if _is_done(outs, out_dir / STATE / f"{item['id']}.json", _key(item, kbh)):
                done[i] = {"id": item["id"], "line": item["_line"], "outputs": [str(p) for p in outs.values()],
                           "status": "skipped", "seconds": round(time.perf_counter() - t0, 4)}
        except (MoueError, OSError):
            pass
    return done


def _located(p: Problem, item: dict) -> str:
    """A problem of an item's option (the CLI would name the --option) is located at its manifest line."""
    if p.path.startswith("--") or p.path in ("<text>", "moue animate"):
        field = p.path.lstrip("-").replace("-", "_") if p.path.startswith("--") else "text"
        return f"{item.get('_where', '<manifest>')}:{item['_line']}:1: {p.code} {field}: {p.message}"
    return p.render()


def _animate_item(item: dict, outs: dict[str, Path], kb_root: Path, key: str, state: Path) -> None:
    from moue.app import animate, make_job, output_data
    from moue.io.atomic import Outputs, begin_run
    begin_run()                                  # what this item reads, not what the worker read before
    options = {k: item[k] for k in ("lang", "speech", "emotion", "lip_emotion", "intensity", "tension",
                                    "articulation", "rate", "fps", "style", "seed") if k in item}
    j = make_job(item.get("input"), text=item.get("text"), timing=item.get("timing"), kb=kb_root,
            audio=bool(item.get("wav")), **options)
    if item.get("wav") and j.speech not in ("festival", "espeak"):
        raise MoueError(Problem("--wav", NOWHERE, 0, "IN010", "needs speech festival or espeak"), exit_code=2)
    result, _, audio = animate(j, want_audio=j.audio, outputs_only=True)
    plan = Outputs(inputs=[j.input, j.timing])
    keys = {f: plan.add(p) for f, p in outs.items()}
    skey = plan.add(state)
    data = {f: (audio if f == "wav" else output_data(j, result, f, item["id"], "", p)) for f, p in outs.items()}
    with plan:
        for f, k in keys.items():
            plan.put(k, data[f])
        plan.put(skey, json.dumps({"key": key, "outputs": [str(p) for p in outs.values()]}) + "\n")


# -- backends ---------------------------------------------------------------------------------------------
def _init_worker(kb_root: str, parent: Optional[int] = None) -> None:
    """A worker loads the KB once (its snapshot), before its first item, and dies with its parent."""
    from moue.heap import keep_freed_memory
    from moue.kb.load.snapshot import cached_kb
    if parent is not None:
        from moue.lifetime import die_with_parent
        die_with_parent(parent)
    keep_freed_memory()
    cached_kb(Path(kb_root), None)


def run(items: list[dict], out_dir: Path, kb_root: Path, jobs: int, backend: str = "process",
        ray_address: Optional[str] = None, progress: bool = True) -> list[dict]:
    from tqdm import tqdm
    check_outputs(items, out_dir, items[0].get("_where") if items else None)
    kbh = kb_hash(kb_root)
    (out_dir / STATE).mkdir(parents=True, exist_ok=True)
    bar = tqdm(total=len(items), unit="doc", disable=not progress, dynamic_ncols=True, file=None)
    results: dict[int, dict] = {}

    def done(i, r):
        results[i] = r
        bar.update(1)
        bar.set_postfix_str(f"{sum(x['status'] == 'failed' for x in results.values())} failed", refresh=False)

    for i, r in skipped_before_start(items, out_dir, kbh).items():
        done(i, r)
    left = [i for i in range(len(items)) if i not in results]
    todo = [items[i] for i in left]

    def done_left(k, r):
        done(left[k], r)

    # never more workers than cores or items (-j 1000 on 40 items started 42 processes: RES7)
    jobs = max(1, min(jobs, os.cpu_count() or 1, len(todo)))
    try:
        if not todo:
            pass                                  # all done already: no worker, no Ray
        elif backend == "ray":
            _run_ray(todo, out_dir, kb_root, kbh, ray_address, done_left)
        elif jobs <= 1:
            _init_worker(str(kb_root))
            for k, item in enumerate(todo):
                done_left(k, run_item(item, str(out_dir), str(kb_root), kbh))
        else:
            _run_pool(todo, out_dir, kb_root, kbh, jobs, done_left)
    except BaseException as exc:
        # SIGTERM, SIGHUP or ^C: the workers are stopped (not waited for), and what finished is kept:
        # the caller writes its report (issue 29, RES8)
        exc.partial = [results[i] for i in sorted(results)]
        raise
    finally:
        bar.close()
    return [results[i] for i in sorted(results)]


def _run_pool(items, out_dir: Path, kb_root: Path, kbh: str, jobs: int, done) -> None:
    from concurrent.futures import ProcessPoolExecutor, as_completed
    import multiprocessing as mp
    pool = ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn"),
                               initializer=_init_worker, initargs=(str(kb_root), os.getpid()))
    try:
        futures = {pool.submit(run_item, item, str(out_dir), str(kb_root), kbh): i for i, item in enumerate(items)}
        for fut in as_completed(futures):
            done(futures[fut], fut.result())
    except BaseException:
        procs = list(getattr(pool, "_processes", {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for proc in procs:                       # an item half-way is abandoned: its outputs are staged only
            proc.terminate()
        for proc in procs:
            proc.join(5)
        raise
    pool.shutdown(wait=True)


def _run_ray(items, out_dir: Path, kb_root: Path, kbh: str, address: Optional[str], done) -> None:
    try:
        import ray  # noqa: F401
    except ImportError:
        raise MoueError(Problem("--backend", NOWHERE, 0, "IN009", "the Ray backend needs Ray: pip install 'moue[ray]'"),
                        exit_code=2) from None
    address = address or os.environ.get("RAY_ADDRESS") or None
    if address is None:
        _run_ray_local(items, out_dir, kb_root, kbh, done)
    else:
        _ray_tasks(items, out_dir, kb_root, kbh, address, done)


def _run_ray_local(items, out_dir: Path, kb_root: Path, kbh: str, done) -> None:
    """A local Ray instance for this batch alone, started in a child process inside a network namespace of
    its own (Linux user namespaces): Ray's servers listen on every interface and have no setting to bind
    the loopback alone (Ray 2.61), so they get a network with nothing but the loopback (issue 29, SEC6).
    The child reports each item's result through a pipe; it dies with this process."""
    import multiprocessing as mp
    ctx = mp.get_context("fork")                 # the child starts single-threaded: it may unshare
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_ray_child, args=(items, str(out_dir), str(kb_root), kbh, send, os.getpid()))
    proc.start()
    send.close()
    failure = None
    try:
        while True:
            try:
                msg = recv.recv()
            except EOFError:
                break
            if msg[0] == "done":
                done(msg[1], msg[2])
            elif msg[0] == "warning":
                import sys
                print(msg[1], file=sys.stderr)
            else:
                failure = MoueError(msg[1], exit_code=msg[2])
    except BaseException:
        proc.terminate()
        proc.join(15)
        raise
    proc.join()
    if failure is not None:
        raise failure
    if proc.exitcode != 0:
        raise MoueError(Problem("--backend", NOWHERE, 0, "IN009", f"the local Ray instance stopped (exit {proc.exitcode})"))


def _ray_child(items, out_dir: str, kb_root: str, kbh: str, send, parent: int) -> None:
    from moue.lifetime import die_with_parent, isolate_network
    die_with_parent(parent)
    code = 0
    try:
        try:
            isolate_network()
        except OSError as exc:
            send.send(("warning", f"moue batch: warning: the local Ray instance could not get a network of its own "
                                  f"({exc.strerror or exc}: user namespaces unavailable?); its servers listen on "
                                  "every network interface (docs/batch.md)"))
        _ray_tasks(items, Path(out_dir), Path(kb_root), kbh, None, lambda i, r: send.send(("done", i, r)))
    except MoueError as exc:
        send.send(("error", exc.problems, exc.exit_code))
    except BaseException as exc:                  # reported, never a traceback in the parent's terminal
        send.send(("error", [Problem("--backend", NOWHERE, 0, "IN009", f"the local Ray instance failed: "
                                     f"{type(exc).__name__}: {exc}")], 1))
        code = 1
    finally:
        send.close()
        os._exit(code)


def _ray_tasks(items, out_dir: Path, kb_root: Path, kbh: str, address: Optional[str], done) -> None:
    import ray
    started = not ray.is_initialized()
    if started:
        import logging
        ray.init(address=address, include_dashboard=False, log_to_driver=False, logging_level=logging.WARNING,
                 runtime_env={"env_vars": {k: v for k, v in os.environ.items() if k.startswith("MOUE_")}})
    try:
        task = ray.remote(run_item)
        pending = {task.remote(item, str(out_dir), str(kb_root), kbh): i for i, item in enumerate(items)}
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                done(pending.pop(ref), ray.get(ref))
    finally:
        if started:
            ray.shutdown()


def write_report(results: list[dict], out_dir: Path) -> Path:
    from moue.io.atomic import write_output
    path = out_dir / "report.jsonl"
    write_output(path, "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in results))
    return path

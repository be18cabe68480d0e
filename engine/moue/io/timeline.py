"""The JSON timeline (schema: schemas/timeline.schema.json, generated from `Timeline` in
timeline_model.py) and the CSV."""

from __future__ import annotations

import json
from typing import Iterator

from moue import faps
from moue.errors import NOWHERE
from moue.io.fastfmt import int_row_blocks


UNITS = ("FAP values are signed integers in FAPU: MNS, MW, ENS, ES, IRISD = 1/1024 of the neutral face's "
         "mouth-nose, mouth-width, eye-nose, eye-separation and iris-diameter distances; AU = 1e-5 rad")


VALUES = "__moue_values__"        # stands for the values in the document until their text goes in


def _values_blocks(values):
    """json.dumps of the (frames, FAPs) integer rows, compact, by the vectorised integer writer (an
    hour is 3 million values: as Python lists and json.dumps, 1.3 s), in blocks of rows (``values``:
    an array of rows, or a list of row blocks: a WrittenTable's), so an hour's text is never made
    whole: each block's rows `v,v\n` become `v,v],[`, and the last row closes the list."""
    blocks = int_row_blocks(values, ",")
    text = next(blocks, None)
    if text is None:
        yield "[]"
        return
    yield "[["
    for following in blocks:
        yield text.decode("ascii").replace("\n", "],[")
        text = following
    yield text[:-1].decode("ascii").replace("\n", "],[") + "]]"


def timeline_json(result) -> str:
    return "".join(timeline_json_blocks(result))


def timeline_json_blocks(result) -> Iterator[str]:
    """The JSON timeline in blocks of text (what `moue animate -o x.json` streams to its file)."""
    utt = result.utt
    units = {"fapu": UNITS, **{faps.BY_NUMBER[n].name: faps.BY_NUMBER[n].unit for n in result.used}}
    doc = {"format": "moue-timeline", "version": 1, "language": result.utt.lang, "fps": result.fps,
           "frames": result.table.n_frames, "duration": round(result.utt.duration, 4), "faps": result.used,
           "names": [faps.BY_NUMBER[n].name for n in result.used], "units": units, "values": VALUES,
           "words": [{"text": w.text, "start": round(utt.phones[w.first_phone].start, 4),
                      "end": round(utt.phones[w.last_phone].end, 4), "chars": [w.char_start, w.char_end]}
                     for w in utt.words],
           "phones": [{"symbol": p.symbol, "start": round(p.start, 4), "end": round(p.end, 4), "word": p.word}
                      for p in result.utt.phones],
           "expressions": [i.as_dict(result.fps) for i in result.instances], "source": result.source}
    text = json.dumps(doc, separators=(",", ":"), ensure_ascii=False)
    # the first occurrence is the values' (every key before them holds KB names and numbers only)
    head, tail = text.split(f'"values":"{VALUES}"', 1)
    yield head + '"values":'
    yield from _values_blocks(result.table.by_frame())
    yield tail + "\n"


def timeline_csv(result) -> str:
    return "".join(timeline_csv_blocks(result))


def timeline_csv_blocks(result) -> Iterator[str]:
    """frame,time,FAP names...; a second header row gives each column's unit (s, then the FAPU); then a
    row per frame, in blocks of rows."""
    yield ("frame,time," + ",".join(faps.BY_NUMBER[n].name for n in result.used) + "\n"
           + "-,s," + ",".join(faps.BY_NUMBER[n].unit for n in result.used) + "\n")
    f, fps = 0, result.fps
    for block in int_row_blocks(result.table.by_frame(), ","):
        rows = block.decode("ascii").splitlines()
        yield "".join(f"{k},{k / fps:.4f},{r}\n" for k, r in enumerate(rows, f))
        f += len(rows)


def _json_timeline(doc):
    """(fps, values, phones, words) of a parsed JSON timeline, every field checked: FAP numbers 1-68 and
    distinct, a value row per frame of numbers within the .fap reader's +-1e6, times that are numbers
    (issue 29, CR3, RES10). A wrong field is a ValueError naming it."""
    import math

    import numpy as np
    if not isinstance(doc, dict) or doc.get("format") != "moue-timeline":
        raise ValueError("not a moue timeline (format: moue-timeline)")

    def number(x, where: str) -> float:
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise ValueError(f"{where}: a number, got {json.dumps(x)[:30]}")
        return float(x)
    fps = number(doc["fps"], "fps")
    nums = doc["faps"]
    if not isinstance(nums, list):
        raise ValueError("faps: a list of FAP numbers")
    for k, n in enumerate(nums):
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 68:
            raise ValueError(f"faps[{k}]: a FAP number from 1 to 68, got {json.dumps(n)[:30]}")
    if len(set(nums)) != len(nums):
        raise ValueError("faps: a FAP number appears twice")
    rows = doc["values"]
    if not isinstance(rows, list) or any(not isinstance(r, list) or len(r) != len(nums) for r in rows):
        raise ValueError(f"values: one list of {len(nums)} numbers per frame")
    arr = np.array(rows, dtype=float).reshape(len(rows), len(nums)) if rows else np.zeros((0, len(nums)))
    if arr.size and not (np.abs(arr) <= 1e6).all():          # NaN fails too
        raise ValueError("values: FAP values are numbers within +-1,000,000")
    values = np.zeros((len(rows), 68))
    if nums:
        values[:, np.array(nums) - 1] = arr

    def tier(key: str, label: str) -> list:
        out = []
        for k, x in enumerate(doc.get(key, [])):
            if not isinstance(x.get(label), str):
                raise ValueError(f"{key}[{k}].{label}: text")
            out.append([x[label], number(x["start"], f"{key}[{k}].start"), number(x["end"], f"{key}[{k}].end")])
        return out
    return fps, values, tier("phones", "symbol"), tier("words", "text")


def read_timeline(path, text: str):
    """moue's own JSON or CSV timeline -> (fps, (F, 68) FAPU values, tiers {words, phones}); bad input is
    a located error. The CSV carries no fps: it is taken from its time column."""
    import numpy as np

    from moue.errors import MoueError, Problem
    shown = str(path)
    tiers = {"words": [], "phones": [], "tags": [], "expressions": []}
    if str(path).lower().endswith(".json"):
        try:
            doc = json.loads(text)
        except RecursionError:
            raise MoueError(Problem(shown, NOWHERE, 0, "IN002", "not a moue JSON timeline: nested too deep")) from None
        except ValueError as exc:
            raise MoueError(Problem(shown, getattr(exc, "lineno", 1), getattr(exc, "colno", 1), "IN002",
                                    f"not JSON: {getattr(exc, 'msg', exc)}")) from None
        try:
            fps, values, tiers["phones"], tiers["words"] = _json_timeline(doc)
        except (ValueError, KeyError, TypeError, AttributeError, IndexError) as exc:
            raise MoueError(Problem(shown, NOWHERE, 0, "IN002", f"not a moue JSON timeline: {exc}")) from None
    else:
        lines = text.splitlines()
        head = lines[0].split(",") if lines else []
        if head[:2] != ["frame", "time"]:
            raise MoueError(Problem(shown, 1, 1, "IN002", "not a moue CSV timeline: the header must start with "
                                    "'frame,time,'"))
        nums = []
        for k, name in enumerate(head[2:], 3):
            fap = faps.resolve(name)
            if fap is None:
                raise MoueError(Problem(shown, NOWHERE, 0, "IN002", f"column {k}: unknown FAP '{name}'"))
            nums.append(fap.number)
        body = [(n, line) for n, line in enumerate(lines[1:], 2) if line and not line.startswith("-,")]
        values = np.zeros((len(body), 68))
        times = []
        for i, (n, line) in enumerate(body):
            cells = line.split(",")
            try:
                times.append(float(cells[1]))
                values[i, np.array(nums, int) - 1] = [float(x) for x in cells[2:2 + len(nums)]]
            except (ValueError, IndexError):
                raise MoueError(Problem(shown, n, 1, "IN002", f"expected {len(head)} numbers")) from None
        fps = 1.0 / (times[1] - times[0]) if len(times) > 1 and times[1] > times[0] else 25.0
    if not (np.isfinite(fps) and 0 < fps <= 10_000) or not np.isfinite(values).all():
        raise MoueError(Problem(shown, NOWHERE, 0, "IN002", "the frame rate and the values must be finite numbers"))
    return fps, values, tiers

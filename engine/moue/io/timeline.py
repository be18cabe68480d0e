"""The JSON timeline (schema: schemas/timeline.schema.json, generated from `Timeline` in
timeline_model.py) and the CSV."""

from __future__ import annotations

import json

from moue import faps
from moue.io.fastfmt import int_rows


def timeline_json(result) -> str:
    ints = result.table.ints().tolist()
    doc = {"format": "moue-timeline", "version": 1, "language": result.utt.lang, "fps": result.fps,
           "frames": len(ints), "duration": round(result.utt.duration, 4), "faps": result.used,
           "names": [faps.BY_NUMBER[n].name for n in result.used], "values": ints,
           "phones": [{"symbol": p.symbol, "start": round(p.start, 4), "end": round(p.end, 4), "word": p.word}
                      for p in result.utt.phones],
           "expressions": [i.as_dict(result.fps) for i in result.instances], "source": result.source}
    return json.dumps(doc, separators=(",", ":"), ensure_ascii=False) + "\n"


def timeline_csv(result) -> str:
    ints = result.table.ints()
    head = "frame,time," + ",".join(faps.BY_NUMBER[n].name for n in result.used)
    times = [f"{f / result.fps:.4f}" for f in range(len(ints))]
    rows = int_rows(ints, ",").decode("ascii").splitlines()
    return head + "\n" + "".join(f"{f},{t},{r}\n" for f, (t, r) in enumerate(zip(times, rows)))

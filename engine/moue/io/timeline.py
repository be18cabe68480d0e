"""The JSON timeline (schema: schemas/timeline.schema.json, generated from `Timeline` in
timeline_model.py) and the CSV."""

from __future__ import annotations

import json

from moue import faps
from moue.io.fastfmt import int_rows


UNITS = ("FAP values are signed integers in FAPU: MNS, MW, ENS, ES, IRISD = 1/1024 of the neutral face's "
         "mouth-nose, mouth-width, eye-nose, eye-separation and iris-diameter distances; AU = 1e-5 rad")


def timeline_json(result) -> str:
    ints = result.table.ints().tolist()
    utt = result.utt
    units = {"fapu": UNITS, **{faps.BY_NUMBER[n].name: faps.BY_NUMBER[n].unit for n in result.used}}
    doc = {"format": "moue-timeline", "version": 1, "language": result.utt.lang, "fps": result.fps,
           "frames": len(ints), "duration": round(result.utt.duration, 4), "faps": result.used,
           "names": [faps.BY_NUMBER[n].name for n in result.used], "units": units, "values": ints,
           "words": [{"text": w.text, "start": round(utt.phones[w.first_phone].start, 4),
                      "end": round(utt.phones[w.last_phone].end, 4), "chars": [w.char_start, w.char_end]}
                     for w in utt.words],
           "phones": [{"symbol": p.symbol, "start": round(p.start, 4), "end": round(p.end, 4), "word": p.word}
                      for p in result.utt.phones],
           "expressions": [i.as_dict(result.fps) for i in result.instances], "source": result.source}
    return json.dumps(doc, separators=(",", ":"), ensure_ascii=False) + "\n"


def timeline_csv(result) -> str:
    """frame,time,FAP names...; a second header row gives each column's unit (s, then the FAPU)."""
    ints = result.table.ints()
    head = ("frame,time," + ",".join(faps.BY_NUMBER[n].name for n in result.used) + "\n"
            + "-,s," + ",".join(faps.BY_NUMBER[n].unit for n in result.used))
    times = [f"{f / result.fps:.4f}" for f in range(len(ints))]
    rows = int_rows(ints, ",").decode("ascii").splitlines()
    return head + "\n" + "".join(f"{f},{t},{r}\n" for f, (t, r) in enumerate(zip(times, rows)))

"""The JSON timeline (schema: schemas/timeline.schema.json, generated from `Timeline`) and the CSV."""

from __future__ import annotations

import json
from typing import Literal, Optional

import numpy as np

from moue import faps
from moue.io.fastfmt import int_rows
from moue.kb.model_base import Strict


class PhoneOut(Strict):
    symbol: str
    start: float
    end: float
    word: int


class ExpressionOut(Strict):
    meaning: str
    tag: str
    line: int
    start_frame: int
    onset_frames: int
    apex_frames: int
    offset_frames: int
    start: float
    end: float
    intensity: float
    emotion: Optional[str] = None


class Timeline(Strict):
    """A moue FAP timeline: per frame the values (FAPU, integers) of the FAPs listed in `faps`."""

    format: Literal["moue-timeline"]
    version: Literal[1]
    language: str
    fps: float
    frames: int
    duration: float
    faps: list[int]
    """FAP numbers (1-68) of the columns of `values`."""
    names: list[str]
    """MPEG-4 names of those FAPs."""
    values: list[list[int]]
    """frames x len(faps) integers in FAPU."""
    phones: list[PhoneOut]
    expressions: list[ExpressionOut]
    source: str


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

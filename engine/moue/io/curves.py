"""`moue curves` output: per frame time and the 7 labial parameters (mm), CSV or JSON."""

from __future__ import annotations

import json

from moue.io.atomic import write_output
from moue.kb.model.names import PARAMS


def curves_csv(st) -> str:
    lines = ["time," + ",".join(PARAMS)]
    for t, row in zip(st.frames, st.curves):
        lines.append(f"{t:.4f}," + ",".join(f"{x:.4f}" for x in row))
    return "\n".join(lines) + "\n"


def curves_json(st) -> str:
    doc = {"fps": st.fps, "units": "mm", "parameters": list(PARAMS), "frames": len(st.frames),
           "time": [round(float(t), 4) for t in st.frames],
           "curves": {p: [round(float(x), 4) for x in st.curves[:, i]] for i, p in enumerate(PARAMS)}}
    return json.dumps(doc, indent=1) + "\n"


def write_curves(st, out, fmt: str, inputs=()) -> None:
    write_output(out, curves_csv(st) if fmt == "csv" else curves_json(st), inputs=inputs)

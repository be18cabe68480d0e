"""``moue kb import-greta-actions``: Greta's aulibrary.xml (action units as FAP sets) -> actions.yaml."""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

from moue import faps
from moue.errors import NOWHERE, MoueError, Problem
from moue.io.atomic import write_output
from moue.kb.tools.greta import _safe_parse


def region_of(numbers: list[int]) -> str:
    def reg(n: int) -> str:
        if 31 <= n <= 38:
            return "brows"
        if 19 <= n <= 30:
            return "eyes"
        if n in (3, 14, 15):
            return "jaw"
        if 4 <= n <= 18 or 51 <= n <= 60:
            return "mouth"
        if 39 <= n <= 42:
            return "cheeks"
        if 61 <= n <= 64:
            return "nose"
        return "head"
    counts = Counter(reg(n) for n in numbers)
    return counts.most_common(1)[0][0] if counts else "head"


def import_actions(xml_path: Path, out: Path) -> Path:
    tree = _safe_parse(xml_path)
    lines = ["# yaml-language-server: $schema=../schemas/actions.schema.json",
             f"# FACS action units as MPEG-4 FAP sets, imported from {xml_path.name} by",
             "# `moue kb import-greta-actions` (do not edit by hand; re-run the importer).",
             "provenance:",
             "  kind: published",
             "  source: \"Greta aulibrary.xml (isir/greta bin/BehaviorRealizer/BehaviorLexicon/, commit 48345c53)\"",
             "  rule: \"FAP numbers written as MPEG-4 names (docs/sources.md#mpeg4-fba); region = the face region of most of "
             "the action's FAPs\"",
             "  notes: \"Greta project, LGPL-3.0 / GPL-3.0; keep this attribution.\"",
             "actions:"]
    decls = tree.getroot().findall("actiondeclaration")
    for el in decls:
        if not el.get("name") or not el.get("name").strip():
            raise MoueError(Problem(str(xml_path), el.sourceline or 1, 1, "IN002", "<actiondeclaration> needs a name"))

    def key(el):
        name = el.get("name")
        digits = "".join(ch for ch in name if ch.isdigit())
        return (int(digits) if digits else 0, name)

    for el in sorted(decls, key=key):
        values: dict[int, int] = {}
        for f in el.findall("fap"):
            try:
                num, raw = int(f.get("num")), float(f.get("value"))
                if not abs(raw) <= 1e6:              # inf and nan too: the .fap reader's bound
                    raise ValueError(raw)
                val = int(round(raw))
            except (TypeError, ValueError, OverflowError):
                raise MoueError(Problem(str(xml_path), f.sourceline or 1, 1, "IN002",
                                        "fap needs integer 'num' and a 'value' within +-1,000,000 FAPU")) from None
            if faps.resolve(num) is None:
                raise MoueError(Problem(str(xml_path), f.sourceline or 1, 1, "IN002", f"unknown FAP {num}"))
            values[num] = val
        if not values:
            continue
        inner = ", ".join(f"{faps.resolve(n).name}: {v}" for n, v in sorted(values.items()))
        name = el.get("name")      # a plain key, or quoted (a newline or a colon stays inside the name)
        lines.append(f"  {name if re.fullmatch(r'[A-Za-z][A-Za-z0-9_.-]*', name) else json.dumps(name)}:")
        lines.append(f"    region: {region_of(list(values))}")
        lines.append(f"    faps: {{{inner}}}")
    if not lines[-1].startswith("    faps:"):       # nothing importable: the file on disk stays as it is
        raise MoueError(Problem(str(xml_path), NOWHERE, 0, "IN002", "no action unit found (expected Greta's aulibrary.xml: "
                                "<actiondeclaration> elements with <fap num= value=>); nothing written"))
    write_output(out, "\n".join(lines) + "\n", inputs=[xml_path])
    return out

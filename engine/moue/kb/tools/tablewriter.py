"""Write a viseme table as YAML (shared by the Greta importer and the emotion derivation)."""

from __future__ import annotations

from pathlib import Path

from moue.io.atomic import write_all

ORDER = ("ULH", "LLH", "JAW", "LW", "UP", "LP", "CR")


def fmt(x: float) -> str:
    s = f"{x:.6g}"
    return s if any(c in s for c in ".en") else s + ".0"


def rounded(x):
    """``float(fmt(v))`` of every value of the array ``x``, exactly, in bulk (the numbers a parse of a
    written table reads back): each value's six significant digits by numpy, and by Python where a
    value lies within 1e-6 of a rounding halfway point or outside 1e-15 .. 1e15 (0, NaN and inf
    stay as they are)."""
    import numpy as np
    x = np.asarray(x, dtype=float)
    out = x.copy()
    a = np.abs(x)
    ok = np.isfinite(x) & (a >= 1e-15) & (a < 1e15)
    k = np.full(x.shape, 0, dtype=np.int64)
    k[ok] = 5 - np.floor(np.log10(a[ok])).astype(np.int64)        # digits after the point
    scale = 10.0 ** np.abs(k)                                     # exact up to 1e22
    a = np.where(ok, a, 1.0)                                      # (the others are Python's)
    r = np.where(k >= 0, a * scale, a / scale)                    # the six digits before the point
    q = np.floor(r + 0.5)
    doubt = ~ok | (np.abs(r - np.floor(r) - 0.5) < 1e-6) | (q >= 1e6) | (q < 1e5)
    doubt &= (x != 0) & ~np.isnan(x) & ~np.isinf(x)           # 0, -0, NaN and inf read back as themselves
    v = np.copysign(np.where(k >= 0, q / scale, q * scale), x)    # one correctly rounded operation
    out[ok] = v[ok]
    for i in np.flatnonzero(doubt).tolist():
        out.flat[i] = float(fmt(float(x.flat[i])))
    return out


def _quoted(x: str) -> str:
    return x if x.startswith('"') else '"' + x + '"'


def table_data(provenance: dict, language: str, emotion: str, sections: dict, fallbacks: dict | None = None,
               rounded: bool = False) -> dict:
    """The plain data a parse of ``render_table``'s text gives (numbers rounded as it writes them), without
    writing or parsing any YAML: a table derived when the KB loads (moue.kb.load.derived). ``rounded``:
    the sections are in that form already, sorted and rounded (moue.kb.tools.derive, in bulk)."""
    out: dict = {"provenance": dict(provenance), "language": language, "emotion": emotion}
    if fallbacks:
        out["fallbacks"] = dict(fallbacks)
    for section in ("vowels", "consonants"):
        if rounded:
            out[section] = sections[section]
            continue
        out[section] = {s: {ctx: {p: {k: (float(f"{x:.6g}") if not isinstance(x, str) else x.strip('"'))
                                      for k, x in sections[section][s][ctx][p].items()} for p in ORDER}
                            for ctx in sorted(sections[section][s])} for s in sorted(sections[section])}
    return out


def render_table(header: list[str], language: str, emotion: str, sections: dict,
                 fallbacks: dict | None = None) -> str:
    """The YAML text of a viseme table. sections: {'vowels'|'consonants': {symbol: {context: {param: {apex, [middle], time, [rule]}}}}}."""
    lines = ["# yaml-language-server: $schema=../../schemas/visemes.schema.json", *header,
             f"language: \"{language}\"", f"emotion: {emotion}"]
    if fallbacks:
        lines.append("fallbacks: {" + ", ".join(f'"{k}": "{v}"' for k, v in fallbacks.items()) + "}")
    for section in ("vowels", "consonants"):
        lines.append(f"{section}:")
        for s in sorted(sections[section]):
            lines.append(f"  \"{s}\":")
            for ctx in sorted(sections[section][s]):
                lines.append(f"    \"{ctx}\":")
                for p in ORDER:
                    v = sections[section][s][ctx][p]
                    inner = ", ".join(f"{k}: {fmt(x) if not isinstance(x, str) else _quoted(x)}" for k, x in v.items())
                    lines.append(f"      {p}: {{{inner}}}")
    return "\n".join(lines) + "\n"


def write_tables(tables: dict[Path, str]) -> list[Path]:
    """Write several tables together: all of them or, on any failure, none (moue.io.atomic)."""
    return write_all(tables)

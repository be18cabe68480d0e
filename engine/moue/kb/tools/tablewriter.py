"""Write a viseme table as YAML (shared by the Greta importer and the emotion derivation)."""

from __future__ import annotations

from pathlib import Path

from moue.io.atomic import write_all

ORDER = ("ULH", "LLH", "JAW", "LW", "UP", "LP", "CR")


def fmt(x: float) -> str:
    s = f"{x:.6g}"
    return s if any(c in s for c in ".en") else s + ".0"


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
                    inner = ", ".join(f"{k}: {fmt(x) if not isinstance(x, str) else x}" for k, x in v.items())
                    lines.append(f"      {p}: {{{inner}}}")
    return "\n".join(lines) + "\n"


def write_tables(tables: dict[Path, str]) -> list[Path]:
    """Write several tables together: all of them or, on any failure, none (moue.io.atomic)."""
    return write_all(tables)

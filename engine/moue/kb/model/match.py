"""The one meaning of a `Match` condition (phoneme, class, type, stressed, not), shared by every
component that selects segments: lip passes, duration factors, emotion derivation."""

from __future__ import annotations

from moue.kb.model.symbols import LangSymbols


def matches(m, base: str, stressed: bool, sym: LangSymbols, classes: dict[str, list[str]]) -> bool:
    """Does a segment (base symbol, stressed) satisfy the Match `m`? (None matches everything.)"""
    if m is None:
        return True
    if m.phoneme is not None and base not in (m.phoneme if isinstance(m.phoneme, list) else [m.phoneme]):
        return False
    if m.class_ is not None:
        names = m.class_ if isinstance(m.class_, list) else [m.class_]
        if not any(base in classes.get(c, ()) for c in names):
            return False
    if m.type is not None and sym.type_of(base) != m.type:
        return False
    if m.stressed is not None and stressed != m.stressed:
        return False
    if m.not_ is not None and matches(m.not_, base, stressed, sym, classes):
        return False
    return True

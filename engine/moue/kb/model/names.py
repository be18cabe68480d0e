"""Names shared by the KB models and the engine, with no dependency (the runtime imports these without
pydantic: see moue/kb/load/snapshot.py)."""

from __future__ import annotations

#: The 7 labial parameters of the paper (§6): upper/lower lip height, jaw, lip width,
#: upper/lower lip protrusion, lip corners. Greta's LipData names: ULO LLO JAW LW ULP LLP CR.
PARAMS: tuple[str, ...] = ("ULH", "LLH", "JAW", "LW", "UP", "LP", "CR")

#: The seven emotions of the recorded corpus (paper §6-7).
RECORDED_EMOTIONS: tuple[str, ...] = ("neutral", "joy", "surprise", "fear", "anger", "disgust", "sadness")


def rule_phones(out) -> list[str]:
    """The phones of a G2P rule's `out` (space-separated text or a list)."""
    return out.split() if isinstance(out, str) else list(out)


def accent_letters(sp) -> frozenset[str]:
    """The letters that write a stress in a speech.yaml: those of the rules that stress their letter
    wherever it stands (à, è), not the contextual ones."""
    return frozenset(r.in_ for r in sp.rules if r.stressed and len(r.in_) == 1 and not r.before and not r.after)

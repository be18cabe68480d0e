"""The APML that moue accepts: Festival's dialect, the Greta extensions and the paper's five
expressivity attributes (§5) on every tag. Attribute values: a tuple = enumerated set; None = free text
(checked by the parser where it has a syntax, e.g. `pause sec`)."""

from __future__ import annotations

EXPRESSIVITY = {"delay": None, "duration": None, "onset": None, "offset": None, "intensity": None,
                "tension": ("strong", "normal", "light"), "articulation": ("hyper", "medium", "hypo")}

_BELIEF = ("gen-spec", "cause-effect", "solutionhood", "suggestion", "modifier", "justification", "contrast")
_PERFORMATIVES = ("greet", "question", "inform", "paraphrase", "suggest", "implore", "order", "propose", "warn",
                  "approve", "praise", "recognize", "disagree", "agree", "criticize", "accept", "advice",
                  "confirm", "incite", "refuse", "ask", "request", "announce", "beg")

TAGS: dict[str, dict] = {
    "apml": {},
    "turnallocation": {"type": ("take", "give"), **EXPRESSIVITY},
    "performative": {"type": _PERFORMATIVES, "affect": None, "certainty": ("certain", "uncertain", "certainlynot"),
                     **EXPRESSIVITY},
    "theme": {"affect": None, "belief-relation": _BELIEF, "certainty": ("certain", "uncertain", "certainlynot"),
              **EXPRESSIVITY},
    "rheme": {"affect": None, "belief-relation": _BELIEF, "certainty": ("certain", "uncertain", "certainlynot"),
              **EXPRESSIVITY},
    "emphasis": {"type": ("theme", "rheme"), "level": ("strong", "medium", "weak"),
                 "x-pitchaccent": ("Hstar", "Lstar", "LplusHstar", "LstarplusH", "HstarplusL", "HplusLstar"),
                 "deictic": None, "adjectival": ("small", "tiny", "subtle", "difficult", "big", "long", "large",
                                                 "great"), "affect": None, **EXPRESSIVITY},
    "affective": {"type": None, "level": None, **EXPRESSIVITY},
    "certainty": {"type": ("certain", "uncertain", "certainlynot"), **EXPRESSIVITY},
    "meta-cognitive": {"type": ("planning", "thinking", "remember"), **EXPRESSIVITY},
    "belief-relation": {"type": _BELIEF, **EXPRESSIVITY},
    "boundary": {"type": ("L", "H", "LL", "HH", "LH", "HL")},
    "pause": {"sec": None},
}

EMPTY_TAGS = ("boundary", "pause")

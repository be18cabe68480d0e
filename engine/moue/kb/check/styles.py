"""Cross-references of the agent styles (expressions/styles/*.yaml) and the APML function coverage lint."""

from __future__ import annotations

from moue import faps
from moue.errors import did_you_mean

APML = "expressions/apml.yaml"
SPEECH_EVENTS = ("pause",)          # raised by the speech itself: a silent phone inside the utterance


def events_of(kb) -> set[str]:
    """Every event name expressions/apml.yaml can raise, plus the speech's own."""
    out = set(SPEECH_EVENTS)
    for e in kb.apml.events:
        out.update(v for v in e.values.values() if v)
        if e.event:
            out.add(e.event)
    return out


def check_styles(ck) -> None:
    kb = ck.kb
    for name, rel in kb.styles.items():
        ck.problems.extend(check_style(kb, kb.models[rel], rel, kb.docs[rel]))


def check_style(kb, st, rel: str, doc) -> list:
    """The names a style uses (expressions, events) exist, and its ranges are ordered."""
    from moue.errors import Problem
    problems = []
    lib = kb.library.expressions
    known = events_of(kb)

    def add(loc, msg, key=False):
        line, col = doc.pos.key(loc) if key else doc.pos.value(loc)
        problems.append(Problem(rel, line, col, "KB026", msg))

    def meaning(loc, m, needs=None):
        if m not in lib:
            add(loc, f"unknown expression '{m}'" + did_you_mean(m, lib), key=loc[-1] == m)
        elif needs and not any(faps.resolve(n).number in needs for n in _faps(kb, lib[m])):
            add(loc, f"expression '{m}' moves none of FAPs {', '.join(map(str, sorted(needs)))}", key=loc[-1] == m)

    def events(loc, table):
        for ev in table:
            if ev not in known:
                add(loc + (ev,), f"unknown event '{ev}' (expressions/apml.yaml raises "
                    f"{', '.join(sorted(known))})" + did_you_mean(ev, known), key=True)

    if st.blink is not None:
        meaning(("blink", "expression"), st.blink.expression, {19, 20})
        events(("blink", "on"), st.blink.on)
        for key in ("rate", "closing", "closed", "opening"):
            r = getattr(st.blink, key)
            if r.min > r.max:
                add(("blink", key, "min"), f"{key}: min {r.min:g} is above max {r.max:g}")
        if not st.blink.rate.min <= st.blink.rate.mean <= st.blink.rate.max:
            add(("blink", "rate", "mean"), f"rate: mean {st.blink.rate.mean:g} is outside the declared range "
                f"{st.blink.rate.min:g}-{st.blink.rate.max:g}")
    if st.gaze is not None:
        for m in st.gaze.directions:
            meaning(("gaze", "directions", m), m, {23, 24, 25, 26})
        events(("gaze", "on"), st.gaze.on)
    if st.head is not None and st.head.nod is not None:
        meaning(("head", "nod", "expression"), st.head.nod.expression, {48})
        events(("head", "nod", "on"), st.head.nod.on)
    if st.head is not None:
        for name, mv in st.head.moves.items():
            for m in mv.expressions:
                meaning(("head", "moves", name, "expressions", m), m, {48, 49, 50})
            events(("head", "moves", name, "on"), mv.on)
    if st.head is not None and st.head.idle is not None and st.head.idle.period.min > st.head.idle.period.max:
        add(("head", "idle", "period", "min"), "period: min is above max")
    return problems


def _faps(kb, ex) -> list[str]:
    names = [n for au in ex.actions for n in kb.actions.actions[au].faps if au in kb.actions.actions]
    return names + list(ex.faps)


def lint_functions(ck) -> None:
    """W107: a communicative function of the accepted dialects that expressions/apml.yaml neither maps
    to a meaning or an event nor declares as having no signal."""
    from moue.apml.vocabulary import FUNCTIONS, TAGS
    apml = ck.kb.apml
    entries = list(apml.meanings) + list(apml.events)
    for tag, attrs in FUNCTIONS.items():
        for attr in attrs:
            mine = [e for e in entries if e.tag == tag and e.attribute == attr]
            silent = [n for n in apml.no_signal if n.tag == tag and n.attribute == attr]
            if attr is None:
                if not mine and not silent:
                    ck.add(APML, ("meanings",), "W107", f"APML function <{tag}> has no mapping: map it to a "
                           "meaning or an event, or declare it under no_signal with the reason", key=True)
                continue
            values = TAGS[tag][attr]
            if any(not e.values for e in mine) or any(n.values is None for n in silent):
                continue                     # the value names the meaning, or every value is declared silent
            if values is None:
                ck.add(APML, ("meanings",), "W107", f"APML function <{tag} {attr}=...> has no mapping", key=True)
                continue
            covered = {v for e in mine for v in e.values} | {v for n in silent for v in n.values or ()}
            missing = [v for v in values if v not in covered]
            if missing:
                ck.add(APML, ("meanings",), "W107", f"APML functions without a mapping: "
                       + ", ".join(f'<{tag} {attr}="{v}">' for v in missing), key=True)

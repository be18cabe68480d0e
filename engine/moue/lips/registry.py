"""The pass table and the interpreter loop (pass order is data: rules/pipeline.yaml).

The set of passes is code, in this one explicit table; their order is data (rules/pipeline.yaml).
Each method declares what it reads and writes; before any data runs, the pipeline is checked: every
read must be written by an earlier pass, and no pass may rewrite what a later-running consumer
already read (e.g. emotion_blend after coarticulation would have no effect: that is an error).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from moue.errors import Problem, did_you_mean
from moue.memo import memo
from moue.lips import (coarticulation, correlation, emotion_blend, fap_mapping, interpolation, qualifiers,
                       speech_rate, targets)

PIPE = "rules/pipeline.yaml"


@dataclass(frozen=True)
class Method:
    run: Callable
    params: str                    # the name of its parameters' model in moue/lips/params.py
    reads: tuple[str, ...]
    writes: tuple[str, ...]
    defaults: tuple = ()           # (name, value) of every parameter (a test checks them against the model)


KP = ("keypoints.consonants", "keypoints.vowels")

PASSES: dict[str, dict[str, Method]] = {
    "targets": {"lookup.v1": Method(targets.lookup_v1, "NoParams", (), ("targets",))},
    "emotion_blend": {"matrix.v1": Method(emotion_blend.matrix_v1, "NoParams", ("targets",), ("targets",))},
    "qualifiers": {"tension_articulation.v1": Method(qualifiers.tension_articulation_v1, "NoParams",
                                                     ("targets",), ("targets",))},
    "consonant_coarticulation": {"logistic.v1": Method(coarticulation.logistic_v1, "NoParams",
                                                       ("targets",), ("keypoints.consonants",))},
    "vowel_coarticulation": {"consonant_groups.v1": Method(coarticulation.consonant_groups_v1, "NoParams",
                                                           ("targets",), ("keypoints.vowels",))},
    "correlation": {"rules.v1": Method(correlation.rules_v1, "NoParams", KP, KP + ("gains",))},
    "speech_rate": {"undershoot.v1": Method(speech_rate.undershoot_v1, "NoParams", KP, KP)},
    "interpolation": {"hermite.v1": Method(interpolation.hermite_v1, "HermiteParams", KP, ("curves",),
                                           (("tangents", "monotone"), ("closures", ())))},
    "fap_mapping": {"linear.v1": Method(fap_mapping.linear_v1, "NoParams", ("curves",), ("faps",))},
}

FINAL = "faps"


def check_pipeline(kb) -> list[Problem]:
    """Static checks of rules/pipeline.yaml: names, methods, params, order. Every problem located."""
    from moue.kb.load.schema_errors import validate_doc
    from moue.kb.load.yamlload import Document
    from moue.lips import params as P

    doc = kb.docs[PIPE]
    problems: list[Problem] = []
    written: dict[str, str] = {}
    consumed_by: dict[str, str] = {}   # artefact -> the first pass that turned it into something else
    for i, spec in enumerate(kb.pipeline.passes):
        loc = ("passes", i)
        if spec.pass_ not in PASSES:
            line, col = doc.pos.value(loc + ("pass",))
            problems.append(Problem(PIPE, line, col, "KB024", f"unknown pass '{spec.pass_}'; available: "
                                    f"{', '.join(PASSES)}" + did_you_mean(spec.pass_, PASSES)))
            continue
        methods = PASSES[spec.pass_]
        if spec.method not in methods:
            line, col = doc.pos.value(loc + ("method",))
            problems.append(Problem(PIPE, line, col, "KB024", f"pass '{spec.pass_}' has no method "
                                    f"'{spec.method}'; available: {', '.join(methods)}"
                                    + did_you_mean(spec.method, methods)))
            continue
        m = methods[spec.method]
        raw = doc.data["passes"][i].get("params", {})
        sub = Document(PIPE, raw, _SubPositions(doc.pos, loc + ("params",)), doc.text)
        _, errs = validate_doc(sub, getattr(P, m.params), loc + ("params",))
        problems.extend(errs)
        line, col = doc.pos.value(loc + ("pass",))
        for r in m.reads:
            if r not in written:
                problems.append(Problem(PIPE, line, col, "KB024", f"pass '{spec.pass_}' needs '{r}', which no "
                                        "earlier pass produces"))
        for w in m.writes:
            if w in consumed_by:
                problems.append(Problem(PIPE, line, col, "KB024", f"pass '{spec.pass_}' changes '{w}' after "
                                        f"'{consumed_by[w]}' has used it; move it before '{consumed_by[w]}'"))
        for r in set(m.reads) - set(m.writes):
            consumed_by.setdefault(r, spec.pass_)
        for w in m.writes:
            written[w] = spec.pass_
        if "interpolation" == spec.pass_:
            for c in P.HermiteParams.model_validate(raw).closures if not errs else []:
                for lang in kb.languages:
                    if c not in kb.languages[lang].manifest.classes:
                        line2, col2 = doc.pos.value(loc + ("params", "closures"))
                        problems.append(Problem(PIPE, line2, col2, "KB021", f"unknown phoneme class '{c}' "
                                                f"(language '{lang}')"
                                                + did_you_mean(c, kb.languages[lang].manifest.classes)))
    if FINAL not in written and not problems:
        line, col = doc.pos.value(("passes",))
        problems.append(Problem(PIPE, line, col, "KB024", f"the pipeline never produces '{FINAL}' "
                                "(it must end with fap_mapping)"))
    return problems


class _SubPositions:
    """Positions of a sub-tree of a document (so a method's params errors point into pipeline.yaml)."""

    def __init__(self, pos, prefix: tuple):
        self.pos, self.prefix = pos, prefix

    def value(self, loc):
        return self.pos.value(self.prefix + tuple(loc))

    def key(self, loc):
        return self.pos.key(self.prefix + tuple(loc))

    def origin(self, loc):
        return self.pos.origin(self.prefix + tuple(loc))


_PLAN: dict = {}


def plan(pipeline) -> list[tuple[Method, dict]]:
    """The declared passes with their params (validated with the pipeline; the defaults filled in),
    built once per pipeline."""
    def make():
        out = []
        for s in pipeline.passes:
            m = PASSES[s.pass_][s.method]
            params = {k: list(v) if isinstance(v, tuple) else v for k, v in m.defaults}
            params.update(s.params or {})
            out.append((m, params))
        return out
    return memo(_PLAN, (pipeline,), None, make)


#: What each artefact is held in, for `lean` runs: freed after the last pass that reads it.
#: (kp_g, the gains at the key points, goes with the key points: interpolation reads both)
HELD_IN = {"targets": ("targets", "lookup", "tables", "emotion_weights"),
           "keypoints.consonants": ("kp_t", "kp_v", "kp_ok", "kp_g"),
           "keypoints.vowels": ("kp_t", "kp_v", "kp_ok", "kp_g"), "gains": ("kp_g",)}


def run_passes(kb, st, lean: bool = False):
    """The interpreter: apply the declared passes in order (lesson L6). ``lean``: free each
    intermediate artefact once the last pass reading it has run (an end-to-end run keeps only the
    curves, gains and FAPs; traces and tests of the passes keep everything)."""
    steps = plan(kb.pipeline)
    drops = _drops(kb.pipeline) if lean and st.trace is None else None
    for k, (method, params) in enumerate(steps):
        st = method.run(st, params)
        if drops and drops[k]:
            for name in drops[k]:
                setattr(st, name, None)
    return st


_DROPS: dict = {}


def _drops(pipeline) -> list[tuple[str, ...]]:
    """Per pass, the state attributes no later pass reads (HELD_IN of the artefacts it reads last)."""
    def make():
        steps = plan(pipeline)
        last_read: dict[str, int] = {}
        for k, (method, _) in enumerate(steps):
            for r in method.reads:
                last_read[r] = k
        out: list[tuple[str, ...]] = []
        for k, (method, _) in enumerate(steps):
            names = [n for a, at in last_read.items() if at == k and a not in method.writes for n in HELD_IN.get(a, ())]
            out.append(tuple(dict.fromkeys(names)))
        return out
    return memo(_DROPS, (pipeline,), None, make)

"""Cross-references of the language-independent files: pipeline, emotions, qualifiers, expressions."""

from __future__ import annotations

from moue import faps
from moue.errors import did_you_mean

PIPE = "rules/pipeline.yaml"
EMO = "rules/emotions.yaml"
QUAL = "rules/qualifiers.yaml"


def check_top(ck) -> None:
    from moue.lips.registry import check_pipeline

    kb = ck.kb
    ck.problems.extend(check_pipeline(kb))
    _emotions(ck)
    q = kb.qualifiers
    for key, table in (("default_tension", q.tension), ("default_articulation", q.articulation)):
        value = getattr(q, key)
        if value not in table:
            ck.add(QUAL, (key,), "KB012", f"{key}: '{value}' is not one of the degrees defined above "
                   f"({', '.join(table)})" + did_you_mean(value, table))
    for lang in kb.languages:
        ck.match(QUAL, ("speech_rate", "keep"), ck.raw(QUAL, ("speech_rate", "keep")), lang)
        for i, c in enumerate(kb.face.closure_classes):
            ck.klass("expressions/face.yaml", ("closure_classes", i), c, lang)
    _face(ck)
    _derivation(ck)


def _derivation(ck) -> None:
    from moue.kb.model.names import PARAMS
    DER = "rules/derive-emotions.yaml"
    kb = ck.kb
    der = kb.models.get(DER)
    if der is None:
        return
    for emo, spec in der.emotions.items():
        if emo not in kb.emotions.recorded:
            ck.add(DER, ("emotions", emo), "KB025", f"unknown recorded emotion '{emo}'"
                   + did_you_mean(emo, kb.emotions.recorded), key=True)
        for i, rule in enumerate(spec.rules):
            for p in rule.params:
                if p not in PARAMS:
                    ck.add(DER, ("emotions", emo, "rules", i, "params", p), "KB022", f"unknown lip parameter "
                           f"'{p}'" + did_you_mean(p, PARAMS), key=True)
            if rule.when is not None:
                for lang in kb.languages:
                    ck.match(DER, ("emotions", emo, "rules", i, "when"),
                             ck.raw(DER, ("emotions", emo, "rules", i, "when")), lang)


def _emotions(ck) -> None:
    kb = ck.kb
    e = kb.emotions
    q = kb.qualifiers
    recorded = e.recorded
    for name, emo in e.emotions.items():
        loc = ("emotions", name, "matrix")
        for row in emo.matrix:
            if row not in recorded:
                ck.add(EMO, loc + (row,), "KB025", f"emotion '{name}': unknown recorded emotion '{row}'"
                       + did_you_mean(row, recorded), key=True)
        for row in recorded:
            if row not in emo.matrix:
                ck.add(EMO, loc, "KB028", f"emotion '{name}': matrix has no row '{row}' (write all "
                       f"{len(recorded)} rows)")
        for p in ("ULH", "LLH", "JAW", "LW", "UP", "LP", "CR"):
            if sum(getattr(r, p) for r in emo.matrix.values()) <= 0:
                ck.add(EMO, loc, "KB028", f"emotion '{name}': column {p} is all zero")
        if name in recorded:
            own = emo.matrix.get(name)
            if own is not None and any(getattr(own, p) != 1 for p in type(own).model_fields):
                ck.add(EMO, loc + (name,), "KB028", f"recorded emotion '{name}' must have 1 in its own "
                       "row for every parameter (paper §7)")
        for key, table in (("tension", q.tension), ("articulation", q.articulation)):
            value = getattr(emo, key)
            if value is not None and value not in table:
                ck.add(EMO, ("emotions", name, key), "KB012", f"unknown {key} degree '{value}'"
                       + did_you_mean(value, table))
    for r in recorded:
        if r not in e.emotions:
            ck.add(EMO, ("recorded",), "KB025", f"recorded emotion '{r}' has no matrix in 'emotions'")
    for name, steps in e.intensity_blends.items():
        if name not in e.emotions:
            ck.add(EMO, ("intensity_blends", name), "KB025", f"unknown emotion '{name}'"
                   + did_you_mean(name, e.emotions), key=True)
        for i, step in enumerate(steps):
            target = step.emotion
            if target not in e.emotions:
                ck.add(EMO, ("intensity_blends", name, i, "emotion"), "KB025", f"unknown emotion '{target}'"
                       + did_you_mean(target, e.emotions))
            if i and step.at <= steps[i - 1].at:
                ck.add(EMO, ("intensity_blends", name, i, "at"), "KB012", f"the blends of '{name}' must rise in "
                       f"intensity: {step.at:g} follows {steps[i - 1].at:g}")


def _face(ck) -> None:
    kb = ck.kb
    FACE, ACT, LIB, APML = ("expressions/face.yaml", "expressions/actions.yaml",
                            "expressions/library.yaml", "expressions/apml.yaml")
    for i, lf in enumerate(kb.face.lips):
        for j, ref in enumerate(lf.faps):
            ck.fap(FACE, ("lips", i, "faps", j), ref)
    for k in kb.face.mouth:
        if faps.resolve(k) is None:
            ck.add(FACE, ("mouth", k), "KB023", f"unknown FAP '{k}'" + did_you_mean(k, faps.NAMES), key=True)
    if kb.face.contours is not None:
        for i, pair in enumerate(kb.face.contours.pairs):
            ck.fap(FACE, ("contours", "pairs", i, "inner"), pair.inner)
            ck.fap(FACE, ("contours", "pairs", i, "outer"), pair.outer)
    for name, reg in kb.face.regions.items():
        for i, ref in enumerate(reg.faps):
            ck.fap(FACE, ("regions", name, "faps", i), ref)
    uses_speech = [k for k, p in kb.face.mouth.items() if p == "speech"] + (["default"] if kb.face.default == "speech" else [])
    if uses_speech and kb.face.speaking is None:
        where = ("mouth", uses_speech[0]) if uses_speech[0] != "default" else ("default",)
        ck.add(FACE, where, "KB011", "the 'speech' policy needs `speaking: {crossfade: SECONDS, source: ...}`")
    for au, act in kb.actions.actions.items():
        for k in act.faps:
            if faps.resolve(k) is None:
                ck.add(ACT, ("actions", au, "faps", k), "KB023", f"unknown FAP '{k}'"
                       + did_you_mean(k, faps.NAMES), key=True)
    regions = {"brows", "eyes", "mouth", "cheeks", "nose", "head", "jaw"}
    for name, ex in kb.library.expressions.items():
        for au in ex.actions:
            if au not in kb.actions.actions:
                ck.add(LIB, ("expressions", name, "actions", au), "KB026", f"unknown action unit '{au}'"
                       + did_you_mean(au, kb.actions.actions), key=True)
        for k in ex.faps:
            if faps.resolve(k) is None:
                ck.add(LIB, ("expressions", name, "faps", k), "KB023", f"unknown FAP '{k}'"
                       + did_you_mean(k, faps.NAMES), key=True)
        for k in ex.thresholds:
            if k not in ex.actions and k not in regions:
                ck.add(LIB, ("expressions", name, "thresholds", k), "KB026", f"threshold names '{k}', "
                       "which is neither an action of this expression nor a region", key=True)
        if ex.emotion is not None and ex.emotion not in kb.emotions.emotions:
            ck.add(LIB, ("expressions", name, "emotion"), "KB025", f"unknown emotion '{ex.emotion}'"
                   + did_you_mean(ex.emotion, kb.emotions.emotions))
    from moue.apml.vocabulary import TAGS
    for i, m in enumerate(kb.apml.meanings):
        if m.tag not in TAGS:
            ck.add(APML, ("meanings", i, "tag"), "KB026", f"unknown APML tag '{m.tag}'" + did_you_mean(m.tag, TAGS))
        elif m.attribute is not None and m.attribute not in TAGS[m.tag]:
            ck.add(APML, ("meanings", i, "attribute"), "KB026", f"tag '{m.tag}' has no attribute "
                   f"'{m.attribute}'" + did_you_mean(m.attribute, TAGS[m.tag]))
        for v, meaning in list(m.values.items()) + [(None, m.meaning)]:
            if meaning is not None and meaning not in kb.library.expressions:
                loc = ("meanings", i, "values", v) if v is not None else ("meanings", i, "meaning")
                ck.add(APML, loc, "KB026", f"unknown expression '{meaning}'"
                       + did_you_mean(meaning, kb.library.expressions))
    for key in ("events", "no_signal"):
        for i, m in enumerate(getattr(kb.apml, key)):
            if m.tag not in TAGS:
                ck.add(APML, (key, i, "tag"), "KB026", f"unknown APML tag '{m.tag}'" + did_you_mean(m.tag, TAGS))
            elif m.attribute is not None and m.attribute not in TAGS[m.tag]:
                ck.add(APML, (key, i, "attribute"), "KB026", f"tag '{m.tag}' has no attribute "
                       f"'{m.attribute}'" + did_you_mean(m.attribute, TAGS[m.tag]))
    from moue.kb.check.styles import check_styles
    check_styles(ck)

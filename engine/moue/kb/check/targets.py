"""Cross-references of the avatar mappings (expressions/targets/): every control, viseme, cue and source
is a known name (KB032, with did-you-mean); every phoneme a language lists is in its inventory."""

from __future__ import annotations

from moue.kb.check.lang import ancestors

from moue import faps
from moue.errors import did_you_mean
from moue.targets.names import ARKIT, OCULUS, POLLY, PRESTON_BLAIR, RHUBARB, TALKINGHEAD

ARK = "expressions/targets/arkit.yaml"
CUES = "expressions/targets/cues.yaml"
DERIVED = ("opening", "protrusion")


def source_ok(name: str) -> bool:
    from moue.kb.model.names import PARAMS
    return name in PARAMS or name in DERIVED or name in faps.BY_NAME


def _name(ck, path, loc, name, options, what, key=True) -> bool:
    if name in options:
        return True
    ck.add(path, loc, "KB032", f"unknown {what} '{name}'" + did_you_mean(name, options), key=key)
    return False


def _source(ck, path, loc, name) -> None:
    from moue.kb.model.names import PARAMS
    if not source_ok(name):
        options = [*PARAMS, *DERIVED, *faps.BY_NAME]
        ck.add(path, loc, "KB032", f"unknown source '{name}' (a lip parameter, opening, protrusion or a FAP "
               "name)" + did_you_mean(name, options))


def check_targets(ck) -> None:
    kb = ck.kb
    ark = kb.models.get(ARK)
    if ark is not None:
        for control, terms in ark.controls.items():
            _name(ck, ARK, ("controls", control), control, ARKIT, "ARKit blendshape")
            for i, t in enumerate(terms):
                _source(ck, ARK, ("controls", control, i, "from"), t.source)
                if t.gate is not None:
                    _source(ck, ARK, ("controls", control, i, "gate", "from"), t.gate.source)
    cues = kb.models.get(CUES)
    if cues is None:
        return
    _name(ck, CUES, ("pause",), cues.pause, OCULUS, "Oculus viseme", key=False)
    for i, v in enumerate(cues.protected):
        _name(ck, CUES, ("protected", i), v, OCULUS, "Oculus viseme", key=False)
    for lang, table in cues.languages.items():
        lk = kb.languages.get(lang)
        if lk is None:
            continue                 # a shared mapping may list languages this KB does not hold
        seen: dict[str, str] = {}
        for viseme, phones in table.items():
            if not _name(ck, CUES, ("languages", lang, viseme), viseme, OCULUS, "Oculus viseme"):
                continue
            for k, ph in enumerate(phones):
                if ph not in lk.manifest.phonemes:
                    ck.add(CUES, ("languages", lang, viseme, k), "KB020", f"unknown phoneme '{ph}' (language "
                           f"'{lang}')" + did_you_mean(ph, lk.manifest.phonemes))
                elif ph in seen:
                    ck.add(CUES, ("languages", lang, viseme, k), "KB029", f"'{ph}' is listed under {seen[ph]} "
                           f"too")
                seen.setdefault(ph, viseme)
        missing = [p for p in lk.manifest.phonemes if p not in seen]
        if missing:
            ck.add(CUES, ("languages", lang), "KB032", f"language '{lang}': no viseme for {', '.join(missing)}",
                   key=True)
    for table, values, what in (("rhubarb", RHUBARB, "Rhubarb shape"), ("polly", POLLY, "Polly viseme"),
                                ("talkinghead", TALKINGHEAD, "TalkingHead viseme")):
        mapping = getattr(cues, table)
        for viseme, value in mapping.items():
            _name(ck, CUES, (table, viseme), viseme, OCULUS, "Oculus viseme")
            for k, v in enumerate(value if isinstance(value, list) else [value]):
                cue = v.cue if hasattr(v, "cue") else v
                loc = (table, viseme, k, "cue") if isinstance(value, list) else (table, viseme)
                _name(ck, CUES, loc, cue, values, what, key=False)
        for viseme in OCULUS:
            if viseme not in mapping:
                ck.add(CUES, (table,), "KB032", f"{table}: no entry for the Oculus viseme '{viseme}'", key=True)
    for shape, pb in cues.preston_blair.items():
        _name(ck, CUES, ("preston_blair", shape), shape, RHUBARB, "Rhubarb shape")
        _name(ck, CUES, ("preston_blair", shape), pb, PRESTON_BLAIR, "Preston Blair mouth", key=False)
    for shape, viseme in cues.oculus_of_shape.items():
        _name(ck, CUES, ("oculus_of_shape", shape), shape, RHUBARB, "Rhubarb shape")
        _name(ck, CUES, ("oculus_of_shape", shape), viseme, OCULUS, "Oculus viseme", key=False)
    for i, rule in enumerate(cues.from_shapes):
        _name(ck, CUES, ("from_shapes", i, "cue"), rule.cue, RHUBARB, "Rhubarb shape", key=False)
        for control in rule.when:
            _name(ck, CUES, ("from_shapes", i, "when", control), control, ARKIT, "ARKit blendshape")
    if cues.from_shapes and cues.from_shapes[-1].when:
        ck.add(CUES, ("from_shapes", len(cues.from_shapes) - 1), "KB032", "the last rule of from_shapes must have "
               "no `when`, so every frame gets a cue", key=True)


def lint_targets(ck) -> None:
    cues = ck.kb.models.get(CUES)
    if cues is None:
        return
    for lang, lk in ck.kb.languages.items():
        if lang not in cues.languages and not any(a in cues.languages for a in ancestors(ck.kb, lang)):
            ck.add(lk.manifest_path, ("id",), "W106", f"language '{lang}' has no mouth-cue classes in {CUES} "
                   "(languages:); its visemes and mouth cues come from the lip shapes")

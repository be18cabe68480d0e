"""Stage 3 (cross-references) and stage 4 (lints) of KB validation.

Checks walk the raw YAML data beside the validated models, so each problem points at the exact
value that names something undefined.
"""

from __future__ import annotations

from typing import Any

from moue import faps
from moue.errors import Problem, did_you_mean
from moue.kb.model.symbols import LangSymbols

MATCH_KEYS = ("phoneme", "class", "not", "prev", "next")


class Checker:
    def __init__(self, kb, lexicons: bool = True):
        self.kb = kb
        self.lexicons = lexicons             # check the lexicon files entry by entry
        self.problems: list[Problem] = []
        self.used_classes: dict[str, set[str]] = {lang: set() for lang in kb.languages}

    def add(self, path: str, loc: tuple, code: str, msg: str, key: bool = False) -> None:
        pos = self.kb.docs[path].pos
        line, col = pos.key(loc) if key else pos.value(loc)
        self.problems.append(Problem(pos.origin(loc), line, col, code, msg))

    def raw(self, path: str, loc: tuple) -> Any:
        cur = self.kb.docs[path].data
        for part in loc:
            cur = cur[part]
        return cur

    # -- names -------------------------------------------------------------------------------
    def phoneme(self, path, loc, name, lang, what="phoneme"):
        sym: LangSymbols = LangSymbols.of(self.kb.languages[lang].manifest)
        if name not in sym.inventory:
            self.add(path, loc, "KB020", f"unknown {what} '{name}' (language '{lang}')"
                     + did_you_mean(name, sym.inventory))

    def klass(self, path, loc, name, lang):
        classes = self.kb.languages[lang].manifest.classes
        if name not in classes:
            self.add(path, loc, "KB021", f"unknown phoneme class '{name}' (language '{lang}')"
                     + did_you_mean(name, classes))
        else:
            self.used_classes[lang].add(name)

    def fap(self, path, loc, ref):
        if faps.resolve(ref) is None:
            self.add(path, loc, "KB023", f"unknown FAP '{ref}'" + did_you_mean(ref, faps.NAMES))

    def match(self, path, loc, raw, lang):
        """Check a Match / When mapping (phoneme, class, not, prev, next) at ``loc``."""
        if not isinstance(raw, dict):
            return
        for key in ("phoneme", "class"):
            if key not in raw:
                continue
            values = raw[key] if isinstance(raw[key], list) else [raw[key]]
            for i, v in enumerate(values):
                vloc = loc + (key, i) if isinstance(raw[key], list) else loc + (key,)
                if key == "phoneme":
                    self.phoneme(path, vloc, v, lang)
                else:
                    self.klass(path, vloc, v, lang)
        for key in ("not", "prev", "next"):
            if isinstance(raw.get(key), dict):
                self.match(path, loc + (key,), raw[key], lang)

    def when_list(self, path, loc, lang):
        raw = self.raw(path, loc)
        items = raw if isinstance(raw, list) else [raw]
        for i, item in enumerate(items):
            self.match(path, loc + (i,) if isinstance(raw, list) else loc, item, lang)


def cross_reference(kb, lexicons: bool = True) -> list[Problem]:
    from moue.kb.check import lang as xref_lang, top as xref_top

    ck = Checker(kb, lexicons)
    for lang in kb.languages:
        xref_lang.check_language(ck, lang)
    xref_top.check_top(ck)
    from moue.kb.check.targets import check_targets
    check_targets(ck)
    kb._used_classes = ck.used_classes
    return sorted(ck.problems)


def lint(kb) -> list[Problem]:
    from moue.kb.check import lang as xref_lang

    ck = Checker(kb)
    used = getattr(kb, "_used_classes", {})
    for lang, lk in kb.languages.items():
        path = lk.manifest_path
        for name in lk.manifest.classes:
            if name not in used.get(lang, set()):
                ck.add(path, ("classes", name), "W101", f"class '{name}' is never used", key=True)
        xref_lang.lint_language(ck, lang)
    from moue.kb.check.targets import lint_targets
    lint_targets(ck)
    from moue.kb.check.styles import lint_functions
    lint_functions(ck)
    from moue.kb.check.sources import lint_sources
    lint_sources(ck)                     # W108: every cited document and file exists
    return sorted(ck.problems)


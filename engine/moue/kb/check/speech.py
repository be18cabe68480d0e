"""Cross-references of a built-in speech model: letters, classes, phones, lexicon, durations."""

from __future__ import annotations

from pathlib import Path

from moue.errors import did_you_mean
from moue.kb.model.names import accent_letters, rule_phones
from moue.kb.model.symbols import LangSymbols


def check_speech(ck, lang: str, path: str, sp, sym: LangSymbols) -> None:
    letters = set(sp.alphabet)
    items = letters | set(sp.letter_classes) | {"#"}
    for cname, members in sp.letter_classes.items():
        for i, ch in enumerate(members):
            if ch not in letters:
                ck.add(path, ("letter_classes", cname, i), "KB020", f"'{ch}' is not in the alphabet")
    for k, v in sp.transliterate.items():
        if any(ch not in letters for ch in v):
            ck.add(path, ("transliterate", k), "KB020", f"transliteration of '{k}' uses letters outside the alphabet")
    for k, v in sp.glides.items():
        for s in (k, v):
            if s not in sym.inventory:
                ck.add(path, ("glides", k), "KB020", f"unknown phoneme '{s}'" + did_you_mean(s, sym.inventory))
    for i, sfx in enumerate(sp.suffixes):
        for key, parts in (("endings", sfx.endings), ("after", sfx.after), ("lemma", sfx.lemma)):
            for j, item in enumerate(parts):
                if not item or any(ch not in letters for ch in item):
                    where = ("suffixes", i, key, j)
                    ck.add(path, where, "KB020", f"suffix '{sfx.id}': '{item}' has a letter outside the alphabet")
    for field in ("inflection", "apocope"):
        for k, others in getattr(sp, field).items():
            for j, ch in enumerate([k] + others):
                if not ch or any(c not in letters for c in ch) or (field == "apocope" and len(ch) != 1):
                    where = (field, k) if j == 0 else (field, k, j - 1)
                    ck.add(path, where, "KB020", f"{field}: '{ch}' " + ("has a letter outside" if len(ch) > 1
                           else "is not a letter of") + " the alphabet")
    for i, rule in enumerate(sp.rules):
        for ch in rule.in_:
            if ch not in letters:
                ck.add(path, ("rules", i, "in"), "KB020", f"rule '{rule.id}': letter '{ch}' is not in the alphabet")
        for ph in rule_phones(rule.out):
            if ph not in sym.inventory:
                ck.add(path, ("rules", i, "out"), "KB020", f"rule '{rule.id}': unknown phoneme '{ph}'"
                       + did_you_mean(ph, sym.inventory))
        for side in ("before", "after"):
            for j, item in enumerate(getattr(rule, side)):
                if item not in items:
                    ck.add(path, ("rules", i, side, j), "KB021", f"rule '{rule.id}': '{item}' is neither a "
                           "letter nor a letter class" + did_you_mean(item, sp.letter_classes))
    for field, label in (("positions", "stress rule"), ("quality", "quality rule")):
        for i, r in enumerate(getattr(sp.stress, field)):
            if r.final_class is not None and r.final_class not in sp.letter_classes:
                ck.add(path, ("stress", field, i, "final_class"), "KB021", f"{label} '{r.id}': "
                       f"'{r.final_class}' is not a letter class" + did_you_mean(r.final_class, sp.letter_classes))
    for i, q in enumerate(sp.stress.quality):
        for key in ("vowel", "becomes"):
            v = getattr(q, key)
            if v not in sym.vowels:
                ck.add(path, ("stress", "quality", i, key), "KB020", f"quality rule '{q.id}': '{v}' is not a vowel"
                       + did_you_mean(v, sym.vowels))
        for key in ("after", "before"):
            for j, ph in enumerate(getattr(q, key)):
                if ph not in sym.inventory:
                    ck.add(path, ("stress", "quality", i, key, j), "KB020", f"quality rule '{q.id}': unknown phoneme "
                           f"'{ph}'" + did_you_mean(ph, sym.inventory))
        for j, ph in enumerate(q.coda_ends):
            if ph not in sym.inventory or ph in sym.vowels:
                ck.add(path, ("stress", "quality", i, "coda_ends", j), "KB020", f"quality rule '{q.id}': coda_ends "
                       f"'{ph}' is not a consonant phoneme" + did_you_mean(ph, sym.inventory))
        for j, seq in enumerate(q.coda):
            for ph in seq.split() or [""]:
                if ph in sym.vowels:
                    why = "is a vowel: a coda holds the consonants before the next vowel"
                elif ph not in sym.inventory:
                    why = "is not a phoneme" + did_you_mean(ph, sym.inventory)
                else:
                    continue
                ck.add(path, ("stress", "quality", i, "coda", j), "KB020", f"quality rule '{q.id}': coda "
                       f"'{seq}': '{ph}' {why}")
    for word, phones in sp.lexicon.items():
        _check_phones(ck, path, ("lexicon", word), f"lexicon entry '{word}'", phones, sym)
    _check_spellings(ck, path, sp, letters)
    _check_accented_endings(ck, path, sp, letters)
    if sp.letter_names is not None:
        ln = sp.letter_names
        if ln.without not in sp.letter_classes:
            ck.add(path, ("letter_names", "without"), "KB021", f"letter_names: '{ln.without}' is not a letter "
                   "class" + did_you_mean(ln.without, sp.letter_classes))
        for letter, phones in ln.names.items():
            if letter not in letters:
                ck.add(path, ("letter_names", "names", letter), "KB020", f"letter_names: '{letter}' is not a "
                       "letter of the alphabet", key=True)
            _check_phones(ck, path, ("letter_names", "names", letter), f"letter_names: '{letter}'", phones, sym)
    for i, grp in enumerate(sp.prefix_alike):
        for j, ph in enumerate(grp):
            if ph not in sym.inventory:
                ck.add(path, ("prefix_alike", i, j), "KB020", f"unknown phoneme '{ph}'" + did_you_mean(ph, sym.inventory))
    for i, prefix in enumerate(sp.prefixes):
        if not prefix or any(ch not in letters for ch in prefix):
            ck.add(path, ("prefixes", i), "KB020", f"prefix '{prefix}' has a letter outside the alphabet")
    for ph in sp.durations.inherent:
        if sym.parse(ph) is None:
            ck.add(path, ("durations", "inherent", ph), "KB020", f"unknown phone '{ph}'"
                   + did_you_mean(ph, sym.spoken), key=True)
    for s, (base, _) in sym.spoken.items():
        if base != "pause" and s not in sp.durations.inherent:
            ck.add(path, ("durations", "inherent"), "KB020", f"no inherent duration for phone '{s}'")
    for i in range(len(sp.durations.factors)):
        ck.match(path, ("durations", "factors", i, "when"), ck.raw(path, ("durations", "factors", i, "when")), lang)


def _check_phones(ck, path: str, where: tuple, label: str, phones: str, sym: LangSymbols) -> None:
    """Every phone of a space-separated phones string (with stress marks) is a phone of the set."""
    for ph in phones.split():
        if sym.parse(ph) is None:
            ck.add(path, where, "KB020", f"{label}: unknown phone '{ph}'" + did_you_mean(ph, sym.spoken))


def _one_accent(label: str, form: str, letters: set[str], accents: set[str]) -> str | None:
    """What is wrong with a form written with its accent (a spelling, an accented ending), if anything:
    a letter outside the alphabet, or not exactly one written accent."""
    bad = [ch for ch in form if ch not in letters]
    if bad:
        return f"{label} '{form}': '{bad[0]}' is not a letter of the alphabet"
    marks = sum(ch in accents for ch in form)
    if marks != 1:
        return f"{label} '{form}' must mark its stressed vowel with one accent (it has {marks})"
    return None


def _check_accented_endings(ck, path: str, sp, letters: set[str]) -> None:
    """stress.accented_endings: letters of the alphabet, one written accent each, not written twice."""
    from moue.speech.letters import unaccented_all
    accents, seen = accent_letters(sp), set()
    for i, group in enumerate(sp.stress.accented_endings):
        for j, ending in enumerate(group.endings):
            where = ("stress", "accented_endings", i, "endings", j)
            problem, plain = _one_accent("accented ending", ending, letters, accents), unaccented_all(ending)
            if problem:
                ck.add(path, where, "KB020", problem)
            elif plain in seen:
                ck.add(path, where, "KB020", f"accented ending '{ending}' is written twice")
            seen.add(plain)


def _check_spellings(ck, path: str, sp, letters: set[str]) -> None:
    """Each form: letters of the alphabet, one written accent (the stressed vowel), one spelling per
    word, and not also in `lexicon`."""
    from moue.speech.g2p import unaccented
    accents = accent_letters(sp)
    seen: dict[str, str] = {}
    for group, forms in sp.spellings.items():
        for j, form in enumerate(forms):
            where = ("spellings", group, j)
            word = unaccented(form)
            problem = _one_accent("spellings:", form, letters, accents)
            if problem:
                ck.add(path, where, "KB020", problem)
            elif word in sp.lexicon:
                ck.add(path, where, "KB020", f"spellings: '{word}' is also in lexicon")
            elif seen.setdefault(word, form) != form:
                ck.add(path, where, "KB020", f"spellings: '{word}' is spelled both '{seen[word]}' and '{form}'")


_LEXICON_CHECKS: dict[tuple, list] = {}      # (path, size, mtime) -> problems


def _checked(lk, sym: LangSymbols, alphabet: frozenset) -> list:
    """The problems of every entry of a lexicon, from the cache folder when the same bytes were checked
    against the same phone set and alphabet by the same code (27,000 Italian entries: 0.5 s of every
    validate after a KB edit that leaves them alone)."""
    import hashlib

    from moue.cachedir import code_digest, read_value, write_value
    from moue.errors import Problem
    from moue.speech.lexicon import Lexicon
    here = Path(__file__).resolve()
    h = hashlib.sha256(b"lexicon-check-1\0" + code_digest(
        (here, here.parents[2] / "speech" / "lexicon.py", here.parents[1] / "model" / "symbols.py")).encode())
    h.update(repr((lk.lexicon_path, lk.manifest.phone_set, lk.manifest.phonemes, sorted(alphabet))).encode())
    h.update(lk.lexicon_file.read_bytes())
    name = f"lexcheck-{h.hexdigest()}"
    got = read_value("yaml", name)
    if got is not None:
        try:
            return [Problem(*p) for p in got]
        except TypeError:
            pass                                   # a damaged entry: check again
    problems = Lexicon(lk.lexicon_path, lk.lexicon_file).check(sym, alphabet)
    write_value("yaml", name, [(p.path, p.line, p.col, p.code, p.message) for p in problems])
    return problems


def check_lexicon(ck, lang: str, lk, sym: LangSymbols) -> None:
    """files.lexicon (every entry; memoised per file state, and on disk by content) and files.lexicon_import."""
    from moue.errors import Problem

    if lk.lexicon_file is not None:
        try:
            st = lk.lexicon_file.stat()
        except OSError:
            line, col = ck.kb.docs[lk.manifest_path].pos.value(("files", "lexicon"))
            ck.problems.append(Problem(lk.manifest_path, line, col, "KB003",
                                       f"file '{lk.manifest.files.lexicon}' named by files.lexicon not found"))
        else:
            key = (str(lk.lexicon_file), st.st_size, st.st_mtime_ns, lk.lexicon_path)
            if key not in _LEXICON_CHECKS:
                alphabet = frozenset(lk.speech.alphabet) if lk.speech else frozenset()
                _LEXICON_CHECKS[key] = _checked(lk, sym, alphabet)
            ck.problems.extend(_LEXICON_CHECKS[key])
    spec = lk.lexicon_import
    if spec is not None:
        path = lk.files["lexicon_import"]
        items = set(sym.inventory) | set(lk.manifest.classes) | {"vowel", "consonant", "#"}
        for i, rw in enumerate(spec.rewrites):
            for key in ("phones", "becomes"):
                for j, ph in enumerate(getattr(rw, key)):
                    if ph not in sym.inventory:
                        ck.add(path, ("rewrites", i, key, j), "KB020", f"rewrite '{rw.id}': unknown phoneme "
                               f"'{ph}'" + did_you_mean(ph, sym.inventory))
            for key in ("before", "after"):
                for j, it in enumerate(getattr(rw, key)):
                    if it not in items:
                        ck.add(path, ("rewrites", i, key, j), "KB021", f"rewrite '{rw.id}': '{it}' is neither a "
                               "phoneme, 'vowel', 'consonant', '#' nor a class" + did_you_mean(it, items))
        for k, v in spec.unstressed.items():
            for ph, key in ((k, True), (v, False)):
                if ph not in sym.inventory:
                    ck.add(path, ("unstressed", k), "KB020", f"unknown phoneme '{ph}'" + did_you_mean(ph, sym.inventory),
                           key=key)
        for i, grp in enumerate(spec.lexical):
            for j, ph in enumerate(grp):
                if ph not in sym.inventory:
                    ck.add(path, ("lexical", i, j), "KB020", f"unknown phoneme '{ph}'"
                           + did_you_mean(ph, sym.inventory))
        for i, rw in enumerate(spec.ending_rewrites):
            for key in ("phones", "becomes"):
                _check_phones(ck, path, ("ending_rewrites", i, key), f"ending rewrite '{rw.id}'",
                              getattr(rw, key), sym)
        for end, phones in spec.regular_endings.items():
            _check_phones(ck, path, ("regular_endings", end), f"regular ending '{end}'", phones, sym)
        if lk.symbols is not None and spec.alphabet != "ipa" and spec.alphabet not in lk.symbols.alphabets:
            ck.add(path, ("alphabet",), "KB030", f"alphabet '{spec.alphabet}' is not in symbols.yaml"
                   + did_you_mean(spec.alphabet, lk.symbols.alphabets))

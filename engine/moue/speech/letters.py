"""The built-in model's letter rules: ordered rewrite rules from rules/<lang>/speech.yaml, then glides
and the word stress.

At each position the first rule whose letters and contexts match wins (rules apply as written, so
earlier rules may bleed later ones: epitran's convention). Then unaccented glide vowels followed by a
vowel become glides (not a vowel a `hiatus` rule wrote), and the word stress is placed (written accent >
stress.positions > the default position), with the quality rules for a default-stressed e or o.
"""

from __future__ import annotations

import unicodedata
from dataclasses import dataclass

from moue.errors import MoueError, Problem, line_col
from moue.kb.model.names import accent_letters, rule_phones
from moue.kb.model.symbols import LangSymbols


def unaccented_all(form: str) -> str:
    """A spelling with every accent taken off (grafìa -> grafia)."""
    return "".join(unicodedata.normalize("NFD", ch)[0] for ch in form)


@dataclass(frozen=True)
class _Rule:
    id: str
    letters: str
    phones: tuple[str, ...]
    before: tuple[frozenset | None, ...]
    """The letters allowed at each place to the left, nearest first (None: the word's edge, '#')."""
    after: tuple[frozenset | None, ...]
    """The same to the right."""
    stressed: bool
    hiatus: bool


class LetterRules:
    def __init__(self, lk):
        self.lk = lk
        self.sp = lk.speech
        self.sym = LangSymbols.of(lk.manifest)
        self.classes = {k: frozenset(v) for k, v in self.sp.letter_classes.items()}
        self.alphabet = frozenset(self.sp.alphabet)
        self.by_first: dict[str, list[_Rule]] = {}
        for r in self.sp.rules:
            rule = _Rule(r.id, r.in_, tuple(rule_phones(r.out)), self._allowed(reversed(r.before)),
                         self._allowed(r.after), r.stressed, r.hiatus)
            self.by_first.setdefault(r.in_[0], []).append(rule)
        self.vowels = set(self.sym.vowels)
        st = self.sp.stress
        self._positions = [(r, tuple(r.endings)) for r in st.positions]
        self._accent_letters = accent_letters(self.sp)
        self._accented_endings = sorted(((unaccented_all(e), e, a.id) for a in st.accented_endings
                                         for e in a.endings), key=lambda t: -len(t[0]))
        self._accented_plain = tuple(plain for plain, _, _ in self._accented_endings)
        self._qualities: dict[str, list[tuple]] = {}     # stressed vowel -> its quality rules, in order
        for q in st.quality:
            self._qualities.setdefault(q.vowel, []).append(
                (q, tuple(q.endings), frozenset(tuple(c.split()) for c in q.coda)))
        self._ruled: dict[str, tuple[str, ...]] = {}     # by_rules, memoised (the derivations ask often)

    # -- letters -------------------------------------------------------------------------------------
    def normalise(self, text: str, path: str = "<text>") -> str:
        """Lower case, NFC, safe transliterations; any other letter outside the alphabet is an error."""
        text = unicodedata.normalize("NFC", text)
        low = text.lower()
        if len(low) == len(text) and all(ch in self.alphabet or not ch.isalpha() for ch in set(low)):
            return low                      # the usual case: nothing to transliterate or refuse
        out = []
        for i, ch in enumerate(text):
            low = ch.lower()
            if low in self.alphabet or not ch.isalpha():
                out.append(low)
            elif low in self.sp.transliterate:
                out.append(self.sp.transliterate[low])
            else:
                raise MoueError(Problem(path, *line_col(text, i), "IN005", f"character '{ch}' (U+{ord(ch):04X}) is "
                                        f"outside the '{self.lk.id}' alphabet and has no safe transliteration"))
        return "".join(out)

    def _allowed(self, items) -> tuple[frozenset | None, ...]:
        """A rule's context items (letters, letter classes, '#') as the sets of letters they allow."""
        return tuple(None if it == "#" else self.classes.get(it, frozenset((it,))) for it in items)

    @staticmethod
    def _context(word: str, j: int, allowed: tuple[frozenset | None, ...], step: int) -> bool:
        """Whether the letters from word[j] on, stepping by `step`, fit `allowed` (None: the edge, which
        ends the match)."""
        for ok in allowed:
            if not 0 <= j < len(word):
                return ok is None
            if ok is None or word[j] not in ok:
                return False
            j += step
        return True

    def by_rules(self, word: str, trace: list[str] | None = None) -> list[str]:
        """The rewrite rules' phones of a word, ignoring every lexicon; `trace` collects the ids of the
        rules applied (rewrites, stress position, vowel quality)."""
        if trace is None:
            got = self._ruled.get(word)
            if got is None:
                got = tuple(self._by_rules(word, None))
                if len(self._ruled) < 200_000:
                    self._ruled[word] = got
            return list(got)
        return self._by_rules(word, trace)

    def _accented(self, word: str, trace: list[str] | None) -> str:
        """The word with the accent of its ending (stress.accented_endings), if it has none written."""
        if not word.endswith(self._accented_plain) or not self._accent_letters.isdisjoint(word):
            return word
        for plain, accented, rule_id in self._accented_endings:
            if word.endswith(plain) and len(word) >= len(plain) + 2:     # (not sèria: two letters before)
                if trace is not None:
                    trace.append(rule_id)
                return word[:-len(plain)] + accented
        return word

    def _by_rules(self, word: str, trace: list[str] | None) -> list[str]:
        word = self._accented(word, trace)
        phones, nuclei = self.segments(word, trace)
        stressed = [k for k, (_, acc, _) in enumerate(phones) if acc]
        target = stressed[0] if stressed else self._default_stress(nuclei, word, trace)
        out = [ph for ph, _, _ in phones]
        if target is not None:
            ph = out[target] if stressed else self._quality(word, out, target, trace)
            out[target] = self.sym.write(ph, True)
        return out

    def segments(self, word: str, trace: list[str] | None = None) -> tuple[list[tuple[str, bool, bool]], list[int]]:
        """The rewrite rules' phones of a word before its stress, each as (phone, stressed by a written
        accent, may become a glide), and the indices of its syllable nuclei."""
        phones: list[tuple[str, bool, bool]] = []      # (phone, accent-stressed, may become a glide)
        i, n = 0, len(word)
        while i < n:
            for r in self.by_first.get(word[i], ()):
                b, a, size = r.before, r.after, len(r.letters)
                # the nearest context letter first, inline (most context rules fail there)
                if b and (b[0] is not None if i == 0 else (b[0] is None or word[i - 1] not in b[0])):
                    continue
                if a and (a[0] is not None if i + size >= n else (a[0] is None or word[i + size] not in a[0])):
                    continue
                if ((size == 1 or word.startswith(r.letters, i))
                        and (len(b) < 2 or self._context(word, i - 1, b, -1))
                        and (len(a) < 2 or self._context(word, i + size, a, +1))):
                    for ph in r.phones:
                        phones.append((ph, r.stressed and ph in self.vowels, not r.hiatus))
                    if trace is not None and (r.before or r.after or r.phones != (r.letters,)):
                        trace.append(r.id)      # (not the plain letter-to-phone ones)
                    i += size
                    break
            else:
                raise ValueError(f"no rule for letter '{word[i]}' in '{word}'")
        # glides: an unaccented glide vowel followed by a vowel (not the two vowels ending a word that
        # has no other, with final_hiatus: due, mio)
        glides = self.sp.glides
        vowels = [k for k, (ph, _, _) in enumerate(phones) if ph in self.vowels]
        hiatus = (self.sp.final_hiatus and len(vowels) == 2 and vowels[1] == vowels[0] + 1
                  and vowels[1] == len(phones) - 1 and not any(acc for _, acc, _ in phones))
        for k in range(len(phones) - 1):
            ph, acc, may_glide = phones[k]
            if ph in glides and not acc and may_glide and phones[k + 1][0] in self.vowels and not hiatus:
                phones[k] = (glides[ph], False, False)
        # a vowel kept in hiatus before another vowel counts with it for the stress position, as a
        # glide would (contìnua, contìnui: the stress falls as in con-ti-nua; colùi is spelled)
        nuclei = [k for k, (ph, _, may_glide) in enumerate(phones) if ph in self.vowels
                  and (may_glide or hiatus or k + 1 >= len(phones) or phones[k + 1][0] not in self.vowels)]
        return phones, nuclei

    def _default_stress(self, nuclei: list[int], word: str, trace: list[str] | None = None) -> int | None:
        st = self.sp.stress
        if not nuclei:
            return None
        if len(nuclei) == 1:
            return nuclei[0] if st.monosyllables else None
        position = st.default
        for rule, endings in self._positions:
            if (len(nuclei) == rule.vowels if rule.vowels else len(nuclei) >= rule.min_vowels) \
                    and word.endswith(endings) and (rule.final_class is None
                                                    or self._final_run(word, rule.final_class) >= rule.min_final):
                position = rule.position
                if trace is not None:
                    trace.append(rule.id)
                break
        at = {"penultimate": -2, "final": -1, "initial": 0, "antepenultimate": -3}[position]
        return nuclei[max(at, -len(nuclei))]           # (initial: 0; too few vowels: the first)

    def _final_run(self, word: str, cls: str) -> int:
        """How many letters of a letter class end the word."""
        letters, n = self.classes[cls], 0
        while n < len(word) and word[-1 - n] in letters:
            n += 1
        return n

    def _quality(self, word: str, phones: list[str], k: int, trace: list[str] | None = None) -> str:
        """Quality of a vowel stressed by the default rule (first matching quality rule)."""
        ph = phones[k]
        coda = next((j for j in range(k + 1, len(phones)) if phones[j] in self.vowels), len(phones)) - k - 1
        last = k + 1 + coda == len(phones)
        closed = coda >= 2 or (last and coda >= 1)     # (a consonant ends the word's last syllable)
        after = None                                   # vowels after it, counted when a rule asks
        for q, endings, codas in self._qualities.get(ph, ()):
            if q.closed_syllable is not None and q.closed_syllable != closed:
                continue
            if q.last_syllable is not None and q.last_syllable != last:
                continue
            if q.vowels_after is not None:
                if after is None:
                    after = sum(p in self.vowels for p in phones[k + 1:])
                if q.vowels_after != after:
                    continue
            if q.after and (k == 0 or phones[k - 1] not in q.after):
                continue
            if q.before and (k + 1 >= len(phones) or phones[k + 1] not in q.before):
                continue
            if codas and tuple(phones[k + 1:k + 1 + coda]) not in codas:
                continue
            if q.coda_ends and (coda < 2 or phones[k + coda] not in q.coda_ends):
                continue
            if endings and not word.endswith(endings):
                continue
            if q.final_class is not None and self._final_run(word, q.final_class) < q.min_final:
                continue
            if trace is not None:
                trace.append(q.id)
            return q.becomes
        return ph

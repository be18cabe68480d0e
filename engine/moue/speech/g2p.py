"""The built-in grapheme-to-phoneme converter: a word's phones from speech.yaml's `lexicon` or
`spellings`, else from the language's lexicon file (files.lexicon), else read like another form of
itself that one of them lists (inflection, suffixes, apocope, prefixes), else by the letter rules
alone (moue/speech/letters.py).
"""

from __future__ import annotations

from moue.speech.letters import LetterRules, unaccented_all
from moue.speech.lexicon import Lexicon


def unaccented(form: str) -> str:
    """A word as written from its dictionary spelling (pòssono -> possono): accents taken off every
    letter but the last (può, perché keep theirs)."""
    return unaccented_all(form[:-1]) + form[-1:]


class G2P(LetterRules):
    def __init__(self, lk):
        super().__init__(lk)
        self.lexicon = {w: p.split() for w, p in self.sp.lexicon.items()}
        self.spelled = {unaccented(f): f for forms in self.sp.spellings.values() for f in forms}
        self._alternations = [(e, o) for e, o in self.sp.inflection.items() if len(e) > 1]
        self._suffixes = [(sfx, tuple(sfx.endings)) for sfx in self.sp.suffixes]
        self._loose = {g: "V" for g in self.sp.glides.values()}
        self._loose.update({ph: grp[0] for grp in self.sp.prefix_alike for ph in grp})
        ways = {"inflection": self._inflection, "suffixes": self._suffix, "apocope": self._truncation,
                "prefixes": self._prefix}
        self._ways = [ways[name] for name in self.sp.derivations]
        ln = self.sp.letter_names
        self._vowel_letters = set(self.sp.letter_classes[ln.without]) if ln is not None else set()
        self._cache: dict[str, list[str]] = {}
        self._file: Lexicon | None = None

    @property
    def file_lexicon(self) -> Lexicon | None:
        """files.lexicon, read on first use."""
        if self._file is None and self.lk.lexicon_file is not None:
            self._file = Lexicon(str(self.lk.lexicon_file), self.lk.lexicon_file)
        return self._file

    # -- words ---------------------------------------------------------------------------------------
    def word(self, word: str) -> list[str]:
        """Phone-set symbols (with stress mark) of one lower-case word."""
        if word in self._cache:
            return self._cache[word]
        out = self._listed(word) or self.derived(word)[0]
        if len(self._cache) < 100_000:
            self._cache[word] = out
        return out

    def derived(self, word: str) -> tuple[list[str], str]:
        """(phones, how) of a word in no lexicon: spelled out when it has no vowel letter (speech.yaml
        letter_names), else read like another form of itself (derivations, in their order), else by
        the rules alone."""
        names = self.sp.letter_names
        if names is not None and len(word) >= names.min_letters \
                and not any(ch in self._vowel_letters for ch in word) and all(ch in names.names for ch in word):
            return [ph for ch in word for ph in names.names[ch].split()], "letter names"
        for way in self._ways:
            got = way(word)
            if got is not None:
                return got
        return self.by_rules(word), "rules"

    def explain(self, word: str) -> tuple[list[str], str, tuple | None]:
        """(phones, how, where) of a word, for `moue phonemes --why`: where is a speech.yaml key path,
        ("lexicon.tsv", line), or None (derived or ruled)."""
        if word in self.lexicon:
            return list(self.lexicon[word]), "speech.yaml lexicon", ("lexicon", word)
        if word in self.spelled:
            form = self.spelled[word]
            group, j = next((g, forms.index(form)) for g, forms in reversed(self.sp.spellings.items())
                            if form in forms)              # (the last, as `spelled` keeps the last)
            return self.by_rules(form), f"spelling '{form}' ({group})", ("spellings", group, j)
        line = self.file_lexicon.line_of(word) if self.file_lexicon is not None else None
        if line is not None:
            return self.file_lexicon.lookup(word, self.sym), "lexicon file", ("lexicon.tsv", line)
        phones, how = self.derived(word)
        if how == "rules":
            trace: list[str] = []
            phones = self.by_rules(word, trace)
            how = "rules " + (" ".join(dict.fromkeys(trace)) or "(letter by letter)")
        return phones, how, None

    def _listed(self, word: str) -> list[str] | None:
        """speech.yaml's lexicon and spellings, then files.lexicon."""
        if word in self.lexicon:
            return list(self.lexicon[word])
        if word in self.spelled:
            return self.by_rules(self.spelled[word])
        lex = self.file_lexicon
        return lex.lookup(word, self.sym) if lex is not None else None

    def _inflected(self, word: str) -> list[str] | None:
        got = self._inflection(word)
        return got[0] if got else None

    def _inflection(self, word: str) -> tuple[list[str], str] | None:
        """Another form of the word (a listed word differing only in its ending: the final letter, or an
        alternation such as ci/co, i/io), read with this word's own ending (speech.yaml inflection)."""
        if len(word) < 4:
            return None
        for end, others in [(word[-1], self.sp.inflection.get(word[-1], ()))] + self._alternations:
            if not word.endswith(end):
                continue
            stem = word[:-len(end)]
            for other in others:
                listed = self._listed(stem + other)
                got = (self._read_like(word, stem + other, listed) if len(end) == len(other) == 1
                       else self._read_like(word, stem + other, listed, drop=None, stem=stem))
                if got is not None:
                    return got, f"inflection: like '{stem + other}'"
        return None

    def _suffix(self, word: str) -> tuple[list[str], str] | None:
        """The word without an unstressed ending (speech.yaml suffixes), with the ending after it:
        parlano from parla (a form of the listed parlare), èsserci from esser (essere truncated). The
        word is listed, inflected or truncated, or, when the suffix names a lemma, read by the rules.
        With a lemma named, a word not listed itself but inflected from a listed form (aspetta, from
        aspetto) needs no listed lemma: only a listed word may be a lemma of its own (america)."""
        for sfx, endings in self._suffixes:
            if not word.endswith(endings):
                continue
            for ending in sfx.endings:
                base = word[:-len(ending)]
                if not (word.endswith(ending) and len(base) >= 3 and base[-1] in sfx.after):
                    continue
                listed = self._listed(base)
                inflected = self._inflected(base) if listed is None else None
                if sfx.lemma and inflected is None and not any(self._listed(base[:-1] + e) for e in sfx.lemma):
                    continue
                # with its lemma listed the word is that lemma's form: the rules may read it
                phones = (listed or inflected or self._truncated(base)
                          or (self.by_rules(base) if sfx.lemma else None))
                got = self._read_like(word, base, phones, drop=0)
                if got is not None:
                    return got, f"suffix {sfx.id}: '{base}' + '{ending}'"
        return None

    def _prefix(self, word: str) -> tuple[list[str], str] | None:
        """A prefix (speech.yaml prefixes), unstressed, and the listed word after it: ripreso from preso."""
        for prefix in self.sp.prefixes:
            rest = word[len(prefix):]
            if not word.startswith(prefix) or len(rest) < 4:
                continue
            listed = self._listed(rest) or self._inflected(rest)
            if listed is None:
                continue
            head = [ph for ph, _, _ in self.segments(prefix)[0]]    # (unstressed: no E, O)
            if self._skeleton(self.by_rules(word), loose=True) == self._skeleton(head + listed, loose=True):
                return head + listed, f"prefix '{prefix}' + '{rest}'"   # (read alone: ri-èsco keeps its i)
        return None

    def _truncated(self, word: str) -> list[str] | None:
        got = self._truncation(word)
        return got[0] if got else None

    def _truncation(self, word: str) -> tuple[list[str], str] | None:
        """The listed full form of a truncated word, without its lost final vowel (speech.yaml apocope)."""
        lost = self.sp.apocope.get(word[-1]) if len(word) >= 3 else None
        for v in lost or ():
            got = self._read_like(word, word + v, self._listed(word + v))
            if got is not None:
                return got, f"apocope: '{word + v}' without its final vowel"
        return None

    def _read_like(self, word: str, other: str, listed: list[str] | None, drop: int | None = 1,
                   stem: str = "") -> list[str] | None:
        """The word read like `other`, another form of it whose phones are `listed` (whose final vowel,
        when it drops, is unstressed), when the rules read the two alike up to where they part: their
        consonants alike, the rules' stress and vowel quality set aside. The form's last `drop` phones
        (its final vowel, none, or, when drop is None, those after the letters `stem` the two share,
        which must then hold the form's stress: scende from scéndere, not vede from vedére) give way
        to the word's own ending, unstressed: its final vowel or alternation (inflection), nothing
        (apocope), or the ending added (suffixes)."""
        if listed is None or (drop != 0 and listed[-1] not in self.vowels):   # (a stressed one ends in 1)
            return None
        ruled = self.by_rules(word)
        theirs = self.by_rules(other)
        k = len(self.by_rules(stem)) if drop is None else len(theirs) - drop   # phones the word keeps
        tail = ruled[k:]
        if drop == 0:                  # an added ending is unstressed, wherever the rules would stress the word
            tail = [self.sym.write(ph, acc) for ph, acc, _ in self.segments(word)[0][k:]]
        if (len(listed) == len(theirs)
                and (drop is not None or any(self.sym.parse(p)[1] for p in listed[:k]))
                and (drop is None or len(tail) == len(word) - len(other) + drop)
                and self._skeleton(theirs[:k]) == self._skeleton(ruled[:k])
                and not any(self.sym.parse(p)[1] for p in tail)):
            return listed[:k] + tail
        return None

    def _skeleton(self, phones: list[str], loose: bool = False) -> list[str]:
        """The consonants, and a mark for each vowel (the rules' stress and vowel quality set aside):
        what two forms of a word must share for one to be read like the other. `loose`: the phones of
        each prefix_alike group alike, and a glide like a vowel (a prefix boundary keeps the s of
        ri-sultato, the i of ri-èsco)."""
        out = ["V" if self.sym.parse(p)[0] in self.vowels else p for p in phones]
        return [self._loose.get(p, p) for p in out] if loose else out

"""A language's pronunciation lexicon file (files.lexicon in the manifest): one word per line,

    word<TAB>phones with stress marks, separated by spaces        # comment lines start with '#'

in the language's phone set, sorted or not. The built-in model looks a word up here after the small
exception lexicon of speech.yaml and before the rewrite rules (a lexicon carries what spelling does
not show: the stressed syllable, e/E and o/O, s/z, ts/dz). Reading is cheap (the text; a few lookups
scan it, more build an index); each entry is checked when it is used, and `moue validate` checks
every line.
"""

from __future__ import annotations

from pathlib import Path

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.kb.model.symbols import PAUSE, LangSymbols


def _well_formed(word: str, tab: str, phones: str) -> bool:
    """A line split at its first tab is `word<TAB>phones`: both present, one tab only."""
    return bool(tab and word and phones.strip() and "\t" not in phones)


class Lexicon:
    #: distinct words looked up by scanning the text before the whole index is built (a short sentence
    #: then costs well under a millisecond instead of indexing every line)
    SCAN_LOOKUPS = 64

    def __init__(self, display: str, path: Path):
        self.display = display
        try:
            self._text = "\n" + path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise MoueError(Problem(display, NOWHERE, 0, "KB003", f"cannot read the lexicon: {exc}")) from None
        self._entries: dict[str, tuple[int, str]] | None = None
        self._scans = 0
        self.problems: list[Problem] = []                      # format problems (once indexed)

    @property
    def entries(self) -> dict[str, tuple[int, str]]:
        """word -> (line number, phones text); the first line of a word wins (validate reports the rest)."""
        if self._entries is None:
            self._entries = {}
            for n, line in enumerate(self._text[1:].splitlines(), 1):
                if not line or line.startswith("#"):
                    continue
                word, tab, phones = line.partition("\t")
                if not _well_formed(word, tab, phones):
                    self.problems.append(Problem(self.display, n, 1, "KB031", "expected 'word<TAB>phones'"))
                    continue
                if word in self._entries:
                    first = self._entries[word][0]
                    self.problems.append(Problem(self.display, n, 1, "KB029", f"word '{word}' is already listed "
                                                 f"at line {first}"))
                    continue
                self._entries[word] = (n, phones)
        return self._entries

    def _find(self, word: str) -> tuple[int, str] | None:
        if self._entries is None and self._scans < self.SCAN_LOOKUPS:
            self._scans += 1
            pos = self._text.find(f"\n{word}\t")
            if pos < 0:
                return None
            end = self._text.find("\n", pos + 1)
            line = self._text[pos + 1:end if end >= 0 else len(self._text)]
            if not _well_formed(*line.partition("\t")):
                return None                                    # malformed: as if absent (validate says)
            phones = line.partition("\t")[2]
            return self._text.count("\n", 0, pos + 1), phones
        return self.entries.get(word)

    def __contains__(self, word: str) -> bool:
        return self._find(word) is not None

    def __len__(self) -> int:
        return len(self.entries)

    def line_of(self, word: str) -> int | None:
        """The line number of a word's entry (for `moue phonemes --why`), None when it is not listed."""
        hit = self._find(word)
        return hit[0] if hit is not None else None

    def lookup(self, word: str, sym: LangSymbols) -> list[str] | None:
        """The checked phones of a word, None when it is not listed (a located KB020/KB031 error when
        its entry is wrong)."""
        hit = self._find(word)
        if hit is None:
            return None
        problems = self.check_entry(word, hit[0], hit[1], sym)
        if problems:
            raise MoueError(problems)
        return hit[1].split()

    def check_entry(self, word: str, n: int, text: str, sym: LangSymbols,
                    alphabet: frozenset[str] | None = None) -> list[Problem]:
        out = []
        if alphabet is not None:
            bad = [ch for ch in word if ch not in alphabet]
            if bad:
                out.append(Problem(self.display, n, 1, "KB031", f"'{word}': letter '{bad[0]}' is not in the "
                                   "alphabet of the speech model (words are written in lower case)"))
        col = len(word) + 2
        stressed = 0
        for ph in text.split(" "):
            parsed = sym.parse(ph) if ph else None
            if parsed is None or parsed[0] == PAUSE:
                out.append(Problem(self.display, n, col, "KB020", f"'{word}': unknown phone '{ph}'"
                                   + did_you_mean(ph, sym.spoken)))
            elif parsed[1]:
                stressed += 1
            col += len(ph) + 1
        if stressed > 1:
            out.append(Problem(self.display, n, len(word) + 2, "KB031", f"'{word}': {stressed} stressed vowels "
                               "(a word has at most one)"))
        return out

    def check(self, sym: LangSymbols, alphabet: frozenset[str]) -> list[Problem]:
        """Every entry (for `moue validate`)."""
        entries = self.entries
        out = list(self.problems)
        for word, (n, text) in entries.items():
            out += self.check_entry(word, n, text, sym, alphabet)
        return out

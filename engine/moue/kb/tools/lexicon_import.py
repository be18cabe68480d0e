"""`moue kb import-lexicon`: an external pronunciation dictionary -> the language's files.lexicon.

Sources (FORMATS, the first pronunciation of each word): gruut's ``lexicon.db`` (SQLite, table
word_phonemes), a WikiPron TSV (``word<TAB>space-separated IPA``), a Montreal Forced Aligner or Kaldi
dictionary (word, optional probabilities, phones) or CMUdict (ARPAbet with stress digits). The conversion is data, in the language's
files.lexicon_import: the alphabet map, the stress mark, characters to ignore, ordered phone
rewrites into the phone set's conventions, and two checks that keep source errors out:

- a stressed final vowel is believed only when the spelling writes an accent (`final_stress_needs`);
- phones that occur only stressed (`unstressed`: E, O) are written closed in an unstressed syllable,
  and in an entry without a stress mark (nor a secondary one, nor a written accent) the one such
  phone, if there is exactly one, is the stress;
- a word with a `regular_endings` suffix must end in its phones (zione: j o1 n e), and
  `ending_rewrites` replace a suffix's regional variant (-óso with z) by the standard;
- the entry must spell like the rewrite rules of speech.yaml, except inside the `lexical` groups
  (stress, e/E, o/O, s/z, ts/dz, i/j, ...): what the lexicon is for; it may also add a
  `hidden_stressed` vowel the rules silence (energia: e n e r dZ i1 a), and inside the
  `allophones` groups the rules' phone is kept (n before a velar is ng whatever the source wrote).

Skipped entries are counted by reason; the rules decide for those words. The output is sorted and
written atomically, with a header naming the source, so it regenerates byte for byte.
"""

from __future__ import annotations

import sqlite3
from collections import Counter
from pathlib import Path
from typing import Iterator

from moue.errors import NOWHERE, MoueError, Problem
from moue.io.atomic import write_output
from moue.kb.model.symbols import LangSymbols


#: the dictionary formats `moue kb import-lexicon --format` reads (issue 33 item 15)
FORMATS = {
    "gruut": "gruut's lexicon.db (SQLite, table word_phonemes)",
    "tsv": "WikiPron TSV: word<TAB>space-separated IPA",
    "mfa": "Montreal Forced Aligner / Kaldi dictionary: word, optional probability columns, phones, "
           "separated by spaces or tabs",
    "cmudict": "CMUdict: WORD  PH1 PH2 ... with stress digits (AH1), ;;; comments, WORD(2) alternates",
}


HEAD_BYTES = 65536          # what the format is told from: the first lines of the file


def source_format(path: Path, fmt: str | None = None) -> str:
    """The format of a dictionary: --format, else the file's suffix (.db, .tsv), else its first lines (one
    tab between word and phones: tsv; ;;; comments or ARPAbet stress digits: cmudict; else mfa)."""
    if not path.is_file():
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN001", "lexicon source not found"), exit_code=2)
    if fmt is not None:
        return fmt
    if path.suffix == ".db":
        return "gruut"
    if path.suffix.lower() == ".tsv":
        return "tsv"                                   # the name says tab-separated (WikiPron's lists)
    with open(path, "rb") as f:
        head = f.read(HEAD_BYTES)
    text = head.decode("utf-8", "replace")
    cut = text.splitlines()
    if len(head) == HEAD_BYTES:
        cut = cut[:-1]                                 # (the last line may be cut short)
    lines = [line for line in cut[:200] if line.strip()]
    if any(line.startswith(";;;") for line in lines):
        return "cmudict"
    entries = [line for line in lines if not line.startswith("#")]
    if entries and all("\t" in line for line in entries):
        first = entries[0].split("\t")
        if len(first) == 2:
            return "tsv"
    import re
    if entries and all(re.fullmatch(r"\S+(\s+[A-Z]+[0-2]?)+\s*", line) for line in entries[:50]):
        return "cmudict"
    return "mfa"


def _is_number(tok: str) -> bool:
    try:
        float(tok)
        return True
    except ValueError:
        return False


def _rows(text: str, fmt: str, shown: str, primary: str) -> list[tuple[str, str]]:
    """(word, space-separated phones) of a text dictionary; stress is written as the language's primary
    stress mark before the stressed phone (CMUdict's digit 1 becomes that mark; 0 and 2 are unstressed)."""
    import re
    rows = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.startswith("#") or (fmt == "cmudict" and line.startswith(";;;")):
            continue
        if fmt == "tsv":
            word, tab, ipa = line.partition("\t")
            if not tab:
                raise MoueError(Problem(shown, n, 1, "IN002", "expected 'word<TAB>IPA' (--format tsv; a "
                                        "dictionary separated by spaces is --format mfa)"))
            rows.append((word, ipa))
            continue
        fields = line.split()
        if len(fields) < 2:
            raise MoueError(Problem(shown, n, 1, "IN002", f"expected a word and its phones (--format {fmt})"))
        word, phones = fields[0], fields[1:]
        if fmt == "mfa":
            while phones and _is_number(phones[0]):       # pronunciation and silence probabilities
                phones = phones[1:]
        else:                                             # cmudict
            if re.search(r"\(\d+\)$", word):
                continue                                  # an alternate pronunciation: the first one is kept
            word = word.lower()
            out = []
            for ph in phones:
                m = re.fullmatch(r"([A-Za-z]+)([0-2]?)", ph)
                if m is None:
                    raise MoueError(Problem(shown, n, line.index(ph) + 1, "IN002", f"'{ph}' is not an ARPAbet "
                                            "phone (letters and an optional stress digit 0-2)"))
                out.append((primary if m.group(2) == "1" else "") + m.group(1).lower())
            phones = out
        if not phones:
            raise MoueError(Problem(shown, n, 1, "IN002", f"the word '{word}' has no phones (--format {fmt})"))
        rows.append((word, " ".join(phones)))
    return rows


def read_source(path: Path, fmt: str | None = None, primary: str = "ˈ") -> Iterator[tuple[str, str]]:
    """(word, phones) pairs, the first pronunciation of each word, of a dictionary in any of FORMATS
    (``fmt``: its format, else told by source_format)."""
    fmt = source_format(path, fmt)
    seen: set[str] = set()
    if fmt == "gruut":
        try:
            # by path, read-only: the path is quoted into the URI ('#' or '?' in a file name stay part of it)
            from urllib.parse import quote
            con = sqlite3.connect(f"file:{quote(str(path.resolve()))}?mode=ro", uri=True)
            rows = con.execute("SELECT word, phonemes FROM word_phonemes ORDER BY word, pron_order").fetchall()
        except sqlite3.Error as exc:
            raise MoueError(Problem(str(path), NOWHERE, 0, "IN001", f"not a gruut lexicon.db: {exc}")) from None
    else:
        from moue.limits import read_bounded
        raw = read_bounded(path, str(path))
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = raw[:exc.start].count(b"\n") + 1
            raise MoueError(Problem(str(path), line, 1, "IN001", f"not UTF-8 text (byte 0x{raw[exc.start]:02x}); "
                                    "save the lexicon as UTF-8")) from None
        rows = _rows(text, fmt, str(path), primary)
    for word, ipa in rows:
        if word not in seen:
            seen.add(word)
            yield word, ipa


class Converter:
    def __init__(self, lk, g2p):
        self.spec = lk.lexicon_import
        self.sym = LangSymbols.of(lk.manifest)
        self.g2p = g2p
        self.table: dict[str, str] = {p.ipa: s for s, p in lk.manifest.phonemes.items() if p.ipa}
        alphabet = lk.symbols.alphabets.get(self.spec.alphabet) if lk.symbols else None
        if alphabet is None and self.spec.alphabet != "ipa":
            raise MoueError(Problem(lk.files["lexicon_import"], NOWHERE, 0, "KB030",
                                    f"alphabet '{self.spec.alphabet}' is not in symbols.yaml"))
        for k, v in (alphabet.map.items() if alphabet else ()):
            if isinstance(v, str) and self.sym.parse(v) is not None and not self.sym.parse(v)[1]:
                self.table[k] = v
        self.group = {ph: i for i, grp in enumerate(self.spec.lexical) for ph in grp}
        self.allo = {ph: i for i, grp in enumerate(self.spec.allophones) for ph in grp}
        self.letters = frozenset(g2p.sp.alphabet)

    def _is(self, ph: str, items: list[str]) -> bool:
        if not items:
            return True
        return any(ph == it or self.sym.type_of(ph) == it or ph in self.sym.members(it) for it in items)

    def phones(self, ipa: str, infer: bool = False) -> list[tuple[str, bool]] | None:
        """(base, stressed) phones of an IPA pronunciation, or None if a symbol is not in the table.
        ``infer``: with no stress mark, the one only-stressed phone is the stress (see `unstressed`)."""
        out: list[tuple[str, bool]] = []
        pending = False
        for tok in ipa.split():
            if tok.startswith(self.spec.primary_stress):
                pending, tok = True, tok[len(self.spec.primary_stress):]
            for ch in self.spec.ignore:
                tok = tok.replace(ch, "")
            if not tok:
                continue
            base = self.table.get(tok)
            if base is None:
                return None
            vowel = self.sym.type_of(base) == "vowel"
            out.append((base, pending and vowel))
            pending = pending and not vowel
        for rw in self.spec.rewrites:
            out = self._rewrite(out, rw)
        un = self.spec.unstressed
        if not un:
            return out
        if infer and not any(st for _, st in out):
            # no stress mark: phones that occur only stressed (E, O) mark the stressed vowel, when
            # there is exactly one of them (prova: p r ɔ v a -> p r O1 v a)
            only = [k for k, (b, _) in enumerate(out) if b in un]
            if len(only) == 1:
                out[only[0]] = (out[only[0]][0], True)
        return [(un.get(b, b) if not st else b, st) for b, st in out]

    def _side(self, items: list[str], ph: str | None) -> bool:
        """A rewrite's context: any phone when none is given; '#' is the word's edge."""
        if not items:
            return True
        if ph is None:
            return "#" in items
        phones = [it for it in items if it != "#"]
        return bool(phones) and self._is(ph, phones)

    def _rewrite(self, seq, rw):
        n, k, res = len(rw.phones), 0, []
        while k < len(seq):
            if ([b for b, _ in seq[k:k + n]] == rw.phones
                    and self._side(rw.before, seq[k - 1][0] if k > 0 else None)
                    and self._side(rw.after, seq[k + n][0] if k + n < len(seq) else None)):
                flags = [s for _, s in seq[k:k + n]] if len(rw.becomes) == n else [False] * len(rw.becomes)
                res += list(zip(rw.becomes, flags))
                k += n
            else:
                res.append(seq[k])
                k += 1
        return res

    def entry(self, word: str, ipa: str) -> tuple[str | None, str]:
        """(phones text, '') for a kept entry, or (None, reason) for a skipped one."""
        if any(ch not in self.letters for ch in word):
            return None, "letters outside the alphabet"
        sp = self.spec
        infer = not (sp.secondary_stress and sp.secondary_stress in ipa) and \
            not (sp.final_stress_needs and any(ch in sp.final_stress_needs for ch in word))
        seq = self.phones(ipa, infer)
        if seq is None:
            return None, "symbols outside the alphabet map"
        stressed = [i for i, (_, s) in enumerate(seq) if s]
        if len(stressed) != 1:
            return None, "no primary stress"
        final = all(self.sym.type_of(b) != "vowel" for b, _ in seq[stressed[0] + 1:])
        if final and self.spec.final_stress_needs and len(seq) > 1 and \
                not any(ch in self.spec.final_stress_needs for ch in word) and \
                sum(self.sym.type_of(b) == "vowel" for b, _ in seq) > 1:
            return None, "final stress without a written accent"
        try:
            ruled = [self.sym.parse(p)[0] for p in self.g2p.by_rules(word)]
        except ValueError:
            return None, "letters the rules do not read"
        if len(seq) == len(ruled) + 1:
            k = stressed[0]
            if seq[k][0] in self.spec.hidden_stressed and self._same(ruled, seq[:k] + seq[k + 1:]) is not None:
                kept = self._same(ruled, seq[:k] + seq[k + 1:])
                seq = kept[:k] + [seq[k]] + kept[k:]
                return self._endings(word, " ".join(self.sym.write(b, s) for b, s in seq))
        kept = self._same(ruled, seq)
        if kept is None:
            return None, "differs from the spelling beyond the lexical groups"
        return self._endings(word, " ".join(self.sym.write(b, s) for b, s in kept))

    def _endings(self, word: str, text: str) -> tuple[str | None, str]:
        """A kept entry's ending: a regional variant rewritten (ending_rewrites), a regular ending
        said otherwise skipped (regular_endings: lanciare with a stressed i)."""
        for rw in self.spec.ending_rewrites:
            if word.endswith(rw.ending) and (" " + text).endswith(" " + rw.phones):
                text = text[:len(text) - len(rw.phones)] + rw.becomes
        for end, phones in self.spec.regular_endings.items():
            if word.endswith(end) and not (" " + text).endswith(" " + phones):
                return None, "a regular ending said otherwise"
        return text, ""

    def _same(self, ruled: list[str], seq: list[tuple[str, bool]]) -> list[tuple[str, bool]] | None:
        """The entry with the rules' allophones, if it spells like the rules up to the lexical groups."""
        if len(ruled) != len(seq):
            return None
        out = []
        for a, (b, st) in zip(ruled, seq):
            if a == b or (a in self.group and self.group.get(b) == self.group[a]):
                out.append((b, st))
            elif a in self.allo and self.allo.get(b) == self.allo[a]:
                out.append((a, st))
            else:
                return None
        return out


def import_lexicon(source: Path, lk, g2p, out: Path, header: list[str], fmt: str | None = None) -> Counter:
    conv = Converter(lk, g2p)
    stats: Counter = Counter()
    lines = []
    for word, ipa in read_source(source, fmt, conv.spec.primary_stress):
        text, reason = conv.entry(word, ipa)
        stats[reason or "kept"] += 1
        if text is not None:
            lines.append(f"{word}\t{text}")
    lines.sort()
    head = [f"# {h}" for h in header]
    head.append(f"# {stats['kept']} entries kept of {sum(stats.values())}; skipped (the rules decide): "
                + ", ".join(f"{r} {n}" for r, n in sorted(stats.items()) if r != "kept"))
    if not lines:                   # nothing importable: the lexicon on disk stays as it is
        raise MoueError(Problem(str(source), NOWHERE, 0, "IN002", "no entry could be imported (" + ", ".join(
            f"{r}: {n}" for r, n in sorted(stats.items())) + "); nothing written"))
    write_output(out, "\n".join(head + lines) + "\n", inputs=[source])
    return stats

"""Model of the built-in speech model (rules/<lang>/speech.yaml): grapheme-to-phoneme rewrite rules,
stress, an exception lexicon and a rule-based duration model (the embedded default timing source)."""

from __future__ import annotations

from typing import Literal, Optional, Union

from pydantic import Field

from moue.kb.model.base import Match, Provenanced, Strict
from moue.kb.model.names import rule_phones


class G2PRule(Strict):
    """A rewrite rule: letters `in` become phones `out` when the contexts match (ordered, first match wins).

    Contexts are sequences of items; an item is a letter, a class name from `letter_classes`, or '#'
    (word boundary). `before` is matched right-aligned just before the letters, `after` just after them."""

    id: str
    """Unique rule id (shown in traces)."""
    in_: str = Field(alias="in", min_length=1)
    """The letters matched."""
    out: Union[str, list[str]]
    """The phones produced (phone-set symbols without stress mark), separated by spaces or as a list;
    [] = silent."""
    before: list[str] = []
    """The context that precedes the letters `in` (left), in spelling order: [V] = after a vowel letter."""
    after: list[str] = []
    """The context that follows the letters `in` (right), in spelling order: [FRONT] = before e or i."""
    stressed: bool = False
    """The vowel produced carries the word's stress (written accents)."""
    hiatus: bool = False
    """The vowel produced stays a vowel before another vowel (not made a glide: continua k o n t i1 n u a)."""
    comment: Optional[str] = None
    source: Optional[str] = None

    @property
    def phones(self) -> list[str]:
        return rule_phones(self.out)


class StressModel(Strict):
    """Where the word stress goes when no rule or lexicon entry says."""

    default: Literal["penultimate", "final", "initial"] = "penultimate"
    """Position of the stressed vowel counted in vowels."""
    monosyllables: bool = True
    """Monosyllables are stressed (Festival Italian: la -> l a1)."""
    quality: list["QualityRule"] = []
    """Rules for the quality of a vowel stressed by the default rule (first match wins), e.g. a
    stressed e in a closed syllable is open: festa f E1 s t a."""
    positions: list["PositionRule"] = []
    """Words the default position does not fit, by spelling ending and count of vowels (first match
    wins); they apply where no lexicon and no written accent decides."""
    accented_endings: list["AccentedEndings"] = []
    """Endings whose stress the spelling does not show, written as a dictionary prints them
    (-grafìa): a word with no written accent that ends in one is read with that accent."""


class AccentedEndings(Strict):
    """Endings read as if written with their accent (fotografia as fotografìa)."""

    id: str
    endings: list[str]
    """Each with one written accent, on its stressed vowel (grafìa, metrìa)."""
    source: Optional[str] = None


class PositionRule(Strict):
    """Stress position for words with one of these endings and this many vowels."""

    id: str
    endings: list[str]
    """Spelling endings (ano, ono)."""
    vowels: Optional[int] = Field(None, ge=1)
    """Exact number of vowels (syllable nuclei) of the word."""
    min_vowels: int = Field(2, ge=1)
    """Least number of vowels (when `vowels` is not given)."""
    final_class: Optional[str] = None
    """A letter class: only when at least `min_final` letters of it end the word."""
    min_final: int = Field(1, ge=1)
    """(with `final_class`) how many (2 letters of C: network, project)."""
    position: Literal["penultimate", "final", "initial", "antepenultimate"]
    source: Optional[str] = None


class QualityRule(Strict):
    """Change the quality of the default-stressed vowel."""

    id: str
    vowel: str
    """The stressed vowel as the rewrite rules produced it (e)."""
    becomes: str
    """Its quality (E)."""
    closed_syllable: Optional[bool] = None
    """Only in a closed syllable (true: two consonants follow it, or consonants up to the word's end)
    or an open one (false)."""
    last_syllable: Optional[bool] = None
    """Only when no vowel follows it in the word (true) or one does (false)."""
    vowels_after: Optional[int] = Field(None, ge=0)
    """Only when exactly this many vowels follow it in the word (2: a proparoxytone, pòvero)."""
    after: list[str] = []
    """Only right after one of these phones (w: uo -> w O1)."""
    before: list[str] = []
    """Only right before one of these phones."""
    coda: list[str] = []
    """Only when the consonants after it, up to the next vowel, are exactly one of these phone
    sequences (`r t`: pòrto; `s s`: gròsso)."""
    coda_ends: list[str] = []
    """Only when those consonants are two or more and end in one of these phones (j: stòria, prèmio)."""
    final_class: Optional[str] = None
    """A letter class: only in words that end in at least `min_final` letters of it."""
    min_final: int = Field(1, ge=1)
    """(with `final_class`) how many."""
    endings: list[str] = []
    """Only in words with one of these spelling endings."""
    source: Optional[str] = None


class DurWhen(Match):
    """Condition of a duration factor (all given keys must hold)."""

    phrase_final: Optional[bool] = None
    """In the last syllable before a pause or the end."""
    word_final: Optional[bool] = None
    """The last phone of its word."""
    closed_syllable: Optional[bool] = None
    """A vowel followed by two consonants before the next vowel."""
    geminate: Optional[bool] = None
    """One half of two identical consecutive consonants."""
    before_geminate: Optional[bool] = None
    """A vowel followed by a geminate."""


class DurationFactor(Strict):
    """A multiplicative factor on the compressible part of a duration (Klatt's PRCNT)."""

    id: str
    when: DurWhen
    factor: float = Field(gt=0)
    source: Optional[str] = None


class Durations(Strict):
    """Klatt-style durations: DUR = (INH - MIN) * PRCNT + MIN, PRCNT = product of the matching factors."""

    inherent: dict[str, float]
    """Phone (with stress mark) -> inherent duration (ms)."""
    minimum_ratio: float = Field(gt=0, le=1)
    """MIN = ratio x INH (Klatt: about 0.45 for vowels)."""
    factors: list[DurationFactor]
    pauses: dict[str, float]
    """Punctuation -> pause (ms)."""
    initial_pause: float = Field(ge=0)
    """Silence before the first word (ms)."""
    final_pause: float = Field(ge=0)
    """Silence after the last word (ms)."""
    source: str


class Speech(Provenanced):
    """The built-in text -> timed phonemes model of a language."""

    alphabet: str
    """Every letter the rules understand (lower case); other letters are transliterated or rejected."""
    transliterate: dict[str, str] = {}
    """Letters rewritten before the rules when that is safe (e.g. ä -> a)."""
    word_joiners: str = ""
    """Characters that keep a word whole when they stand between two letters, and reach the rules as
    letters of it (Finnish vaa'an, Catalan col·lega: "'·"); any other such character splits words
    (Italian l'amico: l + amico). Default: none."""
    letter_classes: dict[str, list[str]]
    """Named letter classes for rule contexts (e.g. V: vowels, FRONT: e i)."""
    glides: dict[str, str] = {}
    """Vowel -> glide it becomes when unstressed and followed by a vowel (i -> j, u -> w)."""
    final_hiatus: bool = False
    """true: in a word whose only two vowels are a glide vowel and the vowel after it, ending the word,
    the glide vowel stays a vowel and takes the stress (due d u1 e, mio m i1 o): a monosyllable ending
    in a stressed rising diphthong writes its accent (più, già, può)."""
    rules: list[G2PRule]
    stress: StressModel
    lexicon: dict[str, str] = {}
    """word -> phones with stress marks, separated by spaces (exceptions to the rules)."""
    letter_names: Optional["LetterNames"] = None
    """How a word with no vowel letter is read: as its letters' names (srl, bmw)."""
    apocope: dict[str, list[str]] = {}
    """Final letter -> the vowels a word may have lost after it (Italian troncamento, n: [e, o]): a word
    of 3+ letters in no lexicon reads like its listed full form without that vowel, when the rules
    read the two alike up to it: aver from avere, buon from buono."""
    inflection: dict[str, list[str]] = {}
    """Final letter -> the final letters of the same word's other forms, in order of preference (Italian
    a: [o, e, i]: bella is the feminine of bello). A word of 4+ letters in no lexicon (shorter ones are
    mostly function words, whose neighbours are other words: dei, dee) takes the phones of the first
    listed other form (its stress, e/E, o/O, s/z) with its own final vowel, when the rules read the
    two alike up to it: volte from volta, mesi from mese; not amici from amico (the rules read c
    differently). A key of more letters is a spelling alternation, tried after the final letter,
    whose forms share the letters before it (ci: [co]: amici, pubblici from amico, pubblico), the
    c read by each form's own rules."""
    spellings: dict[str, list[str]] = {}
    """Words the rules cannot read (lexical stress, e/E, o/O, hiatus), written as Italian dictionaries
    print them: the stressed vowel with its accent (pòsso, dévo, èrano, sìano; è ò open, é ó close),
    in groups under a heading (a verb's infinitive, "function words"). The word is the form with its
    accents taken away, except a final one (può stays può); the rules read the accented form. Looked
    up after `lexicon`, before files.lexicon."""
    derivations: list[Literal["inflection", "suffixes", "apocope", "prefixes"]] = \
        ["inflection", "suffixes", "apocope", "prefixes"]
    """The order in which a word in no lexicon is tried as another form of a listed word (each way is
    the field of that name); the first that reads it wins, else the rules read it alone. Leave one
    out to turn it off."""
    prefixes: list[str] = []
    """Prefixes that leave the word after them as it is (Italian ri-, pre-, con-: ripreso from preso,
    stanotte from notte): a word in no lexicon made of a prefix and a listed word of 4+ letters reads
    as the prefix, unstressed, followed by that word, when the rules read the two alike (the phones
    of a `prefix_alike` group and a glide and its vowel set aside: a prefix keeps the
    listed word's s, and is read alone: ri-èsco)."""
    prefix_alike: list[list[str]] = []
    """Groups of phones the rules may read differently after a prefix than in the word alone (Italian
    [s, z]: risultato, whose s the rules would voice between vowels)."""
    suffixes: list["Suffix"] = []
    """Unstressed endings added to a word without moving its stress (Italian third person plural -no,
    clitic pronouns after an infinitive: èsserci)."""
    durations: Durations


class LetterNames(Strict):
    """A word with none of the letters of class `without` (an acronym: srl, bmw, html) is read as the
    names of its letters, each stressed (esse erre elle), unless a lexicon lists it."""

    without: str
    """The letter class whose letters a word must lack to be spelled out (V)."""
    names: dict[str, str]
    """letter -> the phones of its name, with stress marks (b: b i1)."""
    min_letters: int = Field(2, ge=1)
    """Shorter words are read by the rules (a single letter is mostly a word elided before an
    apostrophe: Italian l', d', c')."""
    source: Optional[str] = None


class Suffix(Strict):
    """An unstressed ending added to a word: a word in no lexicon, made of a word of 3+ letters (listed,
    spelled, inflected or truncated from a listed form) and the ending, reads like that word followed by the
    ending, when the rules read the two alike up to it (parla -> parlano, the stress kept)."""

    id: str
    endings: list[str] = Field(min_length=1)
    """The endings' letters (no; the clitics ci, si, lo...)."""
    after: list[str] = Field(min_length=1)
    """The letters the word must end in (a, o)."""
    lemma: list[str] = []
    """When given, the word without its final letter plus one of these endings must be listed: the
    word is then a form of that lemma (parla: parlare), not another word (america, whose -no word
    americano is not its plural), and the rules may read it when no lexicon does."""
    source: Optional[str] = None


StressModel.model_rebuild()
Speech.model_rebuild()


class EndingRewrite(Strict):
    """An entry whose word ends in `ending` and whose phones end in `phones` ends in `becomes` instead."""

    id: str
    ending: str
    phones: str
    """The entry's last phones, with stress marks (o1 z o)."""
    becomes: str
    source: Optional[str] = None


class PhoneRewrite(Strict):
    """Rewrite a phone sequence of an imported entry into this phone set's conventions (ordered)."""

    id: str
    phones: list[str] = Field(min_length=1)
    """The phones matched (base symbols)."""
    becomes: list[str]
    """What they become."""
    before: list[str] = []
    """The phone just before must be one of these (a symbol, 'vowel', 'consonant', a class, or '#': the
    word's edge); [] = any."""
    after: list[str] = []
    """The phone just after must be one of these; [] = any."""
    source: Optional[str] = None


class LexiconImport(Provenanced):
    """How `moue kb import-lexicon` turns an external pronunciation dictionary into files.lexicon."""

    alphabet: str
    """The alphabet of the source (a name in symbols.yaml; the manifest's `ipa` fields are used too)."""
    primary_stress: str
    """The mark that starts the stressed syllable in the source (IPA ˈ); the next vowel is stressed."""
    ignore: list[str] = []
    """Characters dropped from the source's symbols (secondary stress, length, tie bars)."""
    secondary_stress: Optional[str] = None
    """The source's secondary-stress mark (IPA ˌ): an entry that has one but no primary stress has
    its stress marked only in part, so it is not read from its only-stressed phones (`unstressed`)."""
    rewrites: list[PhoneRewrite] = []
    """Applied in order to every entry, left to right."""
    unstressed: dict[str, str] = {}
    """Phones that occur only stressed -> what they are written as in an unstressed syllable. In an
    entry without a stress mark, a secondary one or a written accent, the one such phone (if there is
    exactly one) is the stressed vowel."""
    final_stress_needs: Optional[str] = None
    """Letters (written accents) without which a stressed final vowel is not believed: the entry is
    skipped and the rules decide (Italian spelling marks every final stress)."""
    lexical: list[list[str]] = []
    """Groups of phones the lexicon may choose between where the rules cannot (e/E, s/z, ...). An entry
    whose phones differ from the rewrite rules' in any other way is taken as a source error and skipped."""
    allophones: list[list[str]] = []
    """Groups of phones the rules predict from the context (n/ng/nf): inside them the rules' phone is kept."""
    ending_rewrites: list["EndingRewrite"] = []
    """Rewrites of an entry's last phones where its spelling has a suffix the source writes in a
    regional variant (Italian -óso with z, the northern norm, for the standard s)."""
    regular_endings: dict[str, str] = {}
    """Spelling ending -> the phones that end every word with it (a suffix that is always said alike:
    Italian zione -> j o1 n e). An entry with that ending whose phones end otherwise is taken as a
    source error and skipped."""
    hidden_stressed: list[str] = []
    """Stressed vowels the spelling writes but the rules silence (the i of ci/gi + vowel: farmacia,
    energia): the lexicon may have one more phone than the rules, this vowel, stressed."""

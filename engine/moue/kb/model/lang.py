"""Models of a language folder: manifest, coarticulation, consonant groups, correlation rules."""

from __future__ import annotations

from typing import Literal, Optional, Union

from pydantic import Field

from moue.kb.model.external import DebianPackage, EspeakVoice, FestivalVoice, TextEncoding
from moue.kb.model.base import (Compare, Degree, Influence, Match, NameOrList, Param, PhonemeType,
                                Provenanced, Strict)


class PhoneSet(Strict):
    """How the language's phone symbols are written."""

    name: str
    """Name of the phone set (Festival's: 'italian', 'radio')."""
    stress_mark: Optional[str] = None
    """Suffix marking a stressed vowel ('1' in Festival's Italian SAMPA: a1 = stressed a). null when phones
    carry no stress (English 'radio': stress comes from the syllable)."""
    pause: str
    """The symbol of silence ('#' in Festival Italian, 'pau' in Festival English)."""
    pause_aliases: list[str] = []
    """Other symbols read as silence in timing files (MBROLA '_', aligners' 'sil', 'sp', '')."""


class Phoneme(Strict):
    """One phoneme of the inventory."""

    type: PhonemeType
    """vowel, consonant or pause. Glides are consonants."""
    ipa: Optional[str] = None
    """The IPA symbol, for people reading the table."""
    example: Optional[str] = None
    """An example word."""


class LanguageFiles(Strict):
    """The files that make the language, relative to the manifest. A missing file is an error."""

    coarticulation: str
    """Vowel influence hierarchy and logistic slopes (paper §8)."""
    consonant_groups: str
    """Which consonants modify which vowel parameters (paper §8)."""
    correlation: str
    """Correlation rules: lip compression, stretching (paper §8)."""
    speech: Optional[str] = None
    """The built-in text-to-timed-phonemes model (grapheme-to-phoneme rules and durations)."""
    lexicon: Optional[str] = None
    """A pronunciation lexicon (word<TAB>phones, one per line) that the built-in model consults after
    speech.lexicon and before its rewrite rules (see moue/speech/lexicon.py)."""
    lexicon_import: Optional[str] = None
    """How `moue kb import-lexicon` converts an external pronunciation dictionary into `lexicon`."""
    symbols: Optional[str] = None
    """Mappings from other alphabets (IPA, X-SAMPA, ARPAbet) to this phone set, for timing files."""
    viseme_map: Optional[str] = None
    """How this language's neutral viseme table is built from another language's measured one
    (`moue kb map-visemes`), when it has no measurements of its own."""
    visemes: dict[str, str]
    """Viseme table per recorded emotion (neutral is required), e.g. {neutral: ../../visemes/it/neutral.yaml}."""


class Festival(Strict):
    """How to get phonemes and audio for this language from the Festival synthesiser."""

    voice: FestivalVoice
    """The Scheme voice function, e.g. voice_lp_diphone (a plain Scheme name: it is called in Festival)."""
    encoding: TextEncoding = "utf-8"
    """Text encoding Festival expects for this voice (Italian: latin-1, see docs/sources.md#festival)."""
    packages: list[DebianPackage]
    """Debian packages providing Festival and the voice (named in the error when they are missing)."""
    stress: Optional[Literal["phone", "syllable"]] = None
    """Where the voice marks stress. phone: on its phone names (Italian a1); syllable: on the syllable
    (Festival's R:SylStructure.parent.stress), which moue turns into the phone set's stress mark on the
    syllable's vowel, so Festival and built-in timing select the same (stressed) targets. Default: phone
    when the phone set has a stress mark, else syllable (English 'radio')."""


class Espeak(Strict):
    """How to get phonemes and audio for this language from espeak-ng (`--speech espeak`)."""

    voice: EspeakVoice
    """The espeak-ng voice (`espeak-ng --voices` lists them), e.g. it, en-gb, cs."""
    alphabet: str = "ipa"
    """The alphabet of this language's symbols.yaml that maps espeak-ng's IPA phoneme names to the phone set."""
    packages: list[DebianPackage] = ["espeak-ng"]
    """Debian packages providing espeak-ng and the voice (named in the error when they are missing)."""


class SpeechRate(Strict):
    """Normal speech rate of the language, against which an utterance's rate is measured (paper §8.1)."""

    normal: float = Field(gt=0)
    """Phonemes per second (pauses excluded) at normal rate."""
    source: str
    """Where the number comes from."""


class Language(Provenanced):
    """The manifest of a language (rules/<id>/language.yaml)."""

    id: str
    """Language id (BCP-47, quoted: 'it', 'en')."""
    extends: Optional[str] = None
    """A dialect: the id of the language it extends. Its manifest and files state only what differs
    (docs/new-language.md#8-dialects); the rest, viseme tables and lexicon included, is the language's."""
    name: str
    """Human name."""
    version: str
    """Version of this language's knowledge base."""
    authors: list[str]
    """Who wrote and maintains it."""
    phone_set: PhoneSet
    """How symbols are written: stress mark, pause symbol."""
    phonemes: dict[str, Phoneme]
    """The inventory: base symbols (without stress mark) with their type."""
    classes: dict[str, list[str]]
    """Named classes of phonemes (bilabial, labiodental, rounded, ...) used by rules instead of repeated lists."""
    files: LanguageFiles
    """The files that make the language."""
    festival: Optional[Festival] = None
    """Festival voice, when Festival can speak the language."""
    espeak: Optional[Espeak] = None
    """espeak-ng voice, when espeak-ng can speak the language."""
    speech_rate: SpeechRate
    """Normal rate, for the speech-rate pass."""
    viseme_fallbacks: dict[str, str] = {}
    """symbol -> symbol whose viseme targets stand in when a table has no entry (as a phoneme or as a
    context), or a pattern with one `*` -> a replacement with one `*` for every symbol it matches
    ("*:": "*" gives each long vowel its short one's targets; "*1": "*" each stressed vowel its
    unstressed one's): a named symbol wins over a pattern; for every emotion table of the language
    (as a phoneme or as a
    context), for every emotion table of the language; a table's own `fallbacks` add to these."""


class Coarticulation(Provenanced):
    """Consonant coarticulation: which vowel dominates which parameter, and how strongly (paper §8, eq. 1)."""

    hierarchy: list[list[str]]
    """Vowels by degree of influence over consonants, strongest level first; vowels of one level rank equal
    (paper §8: u > o > i > e > a)."""
    slopes: dict[Degree, float]
    """Slope b of the logistic function per degree of influence."""
    characterises: dict[str, list[Param]]
    """The lip parameters that characterise each vowel: a vowel acts mainly over these (paper §8)."""
    one_characterises: Influence = "strong"
    """Degree used when only the dominant vowel characterises the parameter."""
    both_characterise: list[Influence]
    """Degree when both vowels characterise the parameter, indexed by their distance in the hierarchy
    (0 = same level); the last entry holds for larger distances."""
    none_characterises: Influence = "linear"
    """Degree when neither vowel characterises the parameter."""


class ConsonantGroup(Strict):
    """A group of consonants that modify the flanking vowels on some parameters (paper §8)."""

    id: str
    """Unique rule id (shown by moue explain)."""
    consonants: Match
    """Which consonants are in the group."""
    parameters: list[Param]
    """The vowel parameters the group acts on."""
    degree: Degree
    """Degree of influence (logistic slope) of the consonant on the vowel."""
    comment: Optional[str] = None
    source: Optional[str] = None


class ConsonantGroups(Provenanced):
    """Vowel coarticulation: consonant groups (rules/<lang>/consonant-groups.yaml)."""

    groups: list[ConsonantGroup]
    """Groups in order; for a parameter the first group that contains the consonant applies."""


class When(Match):
    """A condition on a segment, its neighbours and its parameter values (all must hold)."""

    prev: Optional[Match] = None
    """The previous segment (a pause counts)."""
    next: Optional[Match] = None
    """The next segment (a pause counts)."""
    params: Optional[dict[Param, Compare]] = None
    """Comparisons on the segment's current target values."""
    keypoint: Optional[Literal["apex", "onset", "offset"]] = None
    """Only this key point of a vowel (consonants have just the apex)."""


class Rule(Strict):
    """A correlation rule: when a condition holds, set / scale / add parameter values or FAP gains."""

    id: str
    """Unique rule id, shown by moue explain."""
    when: Union[When, list[When]]
    """Condition; a list means any of its items (OR)."""
    set: Optional[dict[Param, float]] = None
    """Set parameters to values (mm)."""
    scale: Optional[dict[Param, float]] = None
    """Multiply parameters."""
    add: Optional[dict[Param, float]] = None
    """Add to parameters (mm)."""
    max: Optional[dict[Param, float]] = None
    """Upper bound: parameter = min(value, bound)."""
    min: Optional[dict[Param, float]] = None
    """Lower bound: parameter = max(value, bound)."""
    fap_gain: Optional[dict[Union[str, int], float]] = None
    """Multiply these FAPs (names or numbers) around the segment (gain curves are interpolated like the
    parameters). Actions apply in the order set, scale, add, max, min, fap_gain."""
    comment: Optional[str] = None
    source: Optional[str] = None


class Correlation(Provenanced):
    """Correlation rules (rules/<lang>/correlation.yaml), applied in the order written."""

    rules: list[Rule]


class AlphabetMap(Strict):
    """Symbols of another alphabet and the phone-set symbols they stand for."""

    description: Optional[str] = None
    map: dict[str, NameOrList]
    """symbol -> phone-set symbol, or a list for one symbol that is two phones (a diphthong)."""


class Symbols(Provenanced):
    """Mappings from other alphabets to the language's phone set (rules/<lang>/symbols.yaml)."""

    alphabets: dict[str, AlphabetMap]
    """Alphabet name (ipa, xsampa, arpabet, ...) -> mapping."""


class MappedPhone(Strict):
    """A phoneme of the new language built from a measured phoneme of the source language."""

    source: str
    """The source language's symbol (with its stress mark, e.g. i1)."""
    to: Optional[str] = None
    """A second source vowel: its apex becomes the offset-side value (diphthongs as two targets)."""
    scale: dict[Param, float] = {}
    """Multiply these parameters (apex, middle and offset-side values)."""
    add: dict[Param, float] = {}
    """Then add to them (mm)."""
    note: Optional[str] = None
    """Why (the finding or the rule of thumb, with its source)."""


class VisemeMap(Provenanced):
    """Build a viseme table from another language's measured table (rules/<lang>/visemes-from-<src>.yaml)."""

    source_language: str
    """The language whose measured neutral table is used."""
    vowels: dict[str, MappedPhone]
    consonants: dict[str, MappedPhone]
    contexts: dict[str, str]
    """Context written in the new table -> context (symbol or 'pause') looked up in the source table.
    Vowel contexts (for consonants) and consonant contexts (for vowels) together."""

"""Models of the lip tables: visemes, emotion matrices, qualifiers, the pass pipeline."""

from __future__ import annotations

from typing import Any, Optional

from pydantic import Field

from moue.kb.model.base import Match, Provenanced, Strict


class VowelTarget(Strict):
    """A vowel's target on one parameter: three key points (paper §6)."""

    apex: float
    """Value at the target point (mm)."""
    middle: float
    """Value at the two extra key points, between onset and apex and between apex and offset (mm)."""
    time: float = Field(ge=0, le=1)
    """Time of the apex as a fraction of the segment."""
    offset: Optional[float] = None
    """Value at the offset-side key point when it differs from `middle`: a diphthong's second target
    (English ay = a then i). Default: `middle`."""
    rule: Optional[str] = None
    """For derived tables: the id of the rule that produced this value."""


class ConsonantTarget(Strict):
    """A consonant's target on one parameter: one key point (paper §6)."""

    apex: float
    """Value at the target point (mm)."""
    time: float = Field(ge=0, le=1)
    """Time of the target as a fraction of the segment."""
    rule: Optional[str] = None
    """For derived tables: the id of the rule that produced this value."""


class VowelTargets(Strict):
    """The 7 parameters of a vowel in one context."""

    ULH: VowelTarget
    LLH: VowelTarget
    JAW: VowelTarget
    LW: VowelTarget
    UP: VowelTarget
    LP: VowelTarget
    CR: VowelTarget


class ConsonantTargets(Strict):
    """The 7 parameters of a consonant in one vowel context."""

    ULH: ConsonantTarget
    LLH: ConsonantTarget
    JAW: ConsonantTarget
    LW: ConsonantTarget
    UP: ConsonantTarget
    LP: ConsonantTarget
    CR: ConsonantTarget


class VisemeTable(Provenanced):
    """Viseme targets of one language in one recorded emotion (visemes/<lang>/<emotion>.yaml).

    Vowels are keyed by symbol (with the stress mark for stressed vowels: a1) and then by the consonant
    context ('pause' = silence); consonants by symbol and then by the vowel context (base symbols)."""

    language: str
    """The language id."""
    emotion: str
    """The recorded emotion of this table (neutral, joy, surprise, fear, anger, disgust, sadness)."""
    fallbacks: dict[str, str] = {}
    """symbol -> symbol whose entries stand in when the first is missing, as a phoneme or as a context."""
    vowels: dict[str, dict[str, VowelTargets]]
    """vowel -> consonant context -> targets."""
    consonants: dict[str, dict[str, ConsonantTargets]]
    """consonant -> vowel context -> targets."""


class Row(Strict):
    """One row of an emotion matrix: the dependence of each lip parameter on one recorded emotion, in [0, 1]."""

    ULH: float = Field(ge=0, le=1)
    LLH: float = Field(ge=0, le=1)
    JAW: float = Field(ge=0, le=1)
    LW: float = Field(ge=0, le=1)
    UP: float = Field(ge=0, le=1)
    LP: float = Field(ge=0, le=1)
    CR: float = Field(ge=0, le=1)


class Emotion(Strict):
    """A named emotion: its 7x7 matrix (rows = recorded emotions, columns = lip parameters; paper §7)."""

    matrix: dict[str, Row]
    """recorded emotion -> row. All seven rows are written out."""
    tension: Optional[str] = None
    """Default tension degree for this emotion (paper §7.1: fear and anger are tense)."""
    articulation: Optional[str] = None
    """Default articulation degree."""
    comment: Optional[str] = None
    source: Optional[str] = None


class Emotions(Provenanced):
    """Emotion matrices (rules/emotions.yaml)."""

    recorded: list[str]
    """The recorded emotions, i.e. the rows of every matrix (the corpus of paper §6 has seven)."""
    emotions: dict[str, Emotion]
    """Named emotions: the seven pure ones and blends such as mild-joy (paper Table 1)."""
    intensity_max: Optional["IntensityMax"] = None
    """The largest intensity the lips follow (issue 30: beyond it the extrapolated targets leave the data:
    joy at 5 never opened /a/); a larger one is taken as this, with a located warning."""
    intensity_blends: dict[str, list["IntensityAnchor"]] = {}
    """emotion -> its blends at declared intensities. Intensity is continuous (paper §5): the lips'
    weights of an emotion at intensity x interpolate linearly between neutral at 0, these blends at
    their `at` and the pure emotion at 1, and beyond 1 continue along neutral -> pure (exaggeration)."""


class IntensityMax(Strict):
    value: float = Field(ge=1)
    source: str


class IntensityAnchor(Strict):
    at: float = Field(gt=0, lt=1)
    """The intensity at which the blend holds exactly (Table 1's mild-joy: 0.5)."""
    emotion: str
    """The blend (a named emotion of this file)."""
    source: Optional[str] = None


class Tension(Strict):
    """A tension degree (paper §7.1): the amount of muscular strain."""

    compression: float = Field(gt=0)
    """Factor on lip compression (negative ULH/LLH of closures)."""
    stretching: float = Field(gt=0)
    """Factor on lip stretching (positive LW)."""


class Articulation(Strict):
    """An articulation degree (paper §7.1)."""

    amplitude: float = Field(gt=0)
    """Factor on every target's distance from the rest position (hypo < 1: targets may not reach their apex)."""


class RatePoint(Strict):
    ratio: float = Field(gt=0)
    """Utterance rate / normal rate."""
    factor: float = Field(ge=0)
    """Factor on the targets' distance from rest at that ratio."""


class SpeechRateCurve(Strict):
    """Speech-rate scaling (paper §8.1): fast speech pulls targets toward rest, slow speech pronounces
    them well (wider open vowels, stronger bilabial compression); linear between points."""

    points: list[RatePoint]
    """Ratio -> factor, ratios increasing; constant beyond the ends."""
    keep: Match
    """Segments whose targets are never reduced (bilabial closure)."""
    compression: list[RatePoint] = []
    """Ratio -> factor on the compression of the `keep` segments (their ULH/LLH below 0): stronger at a
    slow rate, weaker at a fast one (paper §8.1); [] = unchanged. Closure itself is always kept."""
    source: str


class Qualifiers(Provenanced):
    """Expressivity qualifiers (rules/qualifiers.yaml): tension, articulation, speech rate (paper §7.1, §8.1)."""

    tension: dict[str, Tension]
    """strong / normal / light."""
    articulation: dict[str, Articulation]
    """hyper / medium / hypo."""
    default_tension: str = "normal"
    default_articulation: str = "medium"
    speech_rate: SpeechRateCurve


class PassSpec(Strict):
    """One step of the pipeline."""

    pass_: str = Field(alias="pass")
    """The step's name (a pass of the engine: targets, emotion_blend, ...)."""
    method: str
    """The versioned method that implements it (e.g. logistic.v1); v1 never changes meaning."""
    params: dict[str, Any] = {}
    """The method's parameters (checked by the method's own schema)."""


class Pipeline(Strict):
    """The ordered passes of the lip model (rules/pipeline.yaml). Order is data."""

    passes: list[PassSpec]
    comment: Optional[str] = None

Emotions.model_rebuild()


class Change(Strict):
    """How one parameter changes: value -> value x scale + add (apex and middle values)."""

    scale: float = 1.0
    add: float = 0.0
    positive_only: bool = False
    """Only change positive values (openings), so that closures (negative ULH/LLH) are kept."""


class DerivationRule(Strict):
    """A transform from the neutral table toward a recorded emotion, grounded in a cited finding."""

    id: str
    when: Optional[Match] = None
    """Segments it applies to (default: every vowel and consonant)."""
    params: dict[str, Change]
    """Parameter (ULH ... CR) -> change."""
    finding: str
    """The published finding this rule encodes (direction) and where the magnitude comes from."""


class EmotionDerivation(Strict):
    rules: list[DerivationRule]


class Derivation(Provenanced):
    """Rules that derive emotional viseme tables from the neutral one (rules/derive-emotions.yaml), for
    languages without measured emotional tables (paper §6: the per-emotion ELITE tables are not public)."""

    emotions: dict[str, EmotionDerivation]

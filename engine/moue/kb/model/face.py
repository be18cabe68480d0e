"""Models of the face tables: action units, the expression library, the APML mapping, the FAP mapping."""

from __future__ import annotations

from typing import Literal, Optional, Union

from pydantic import Field

from moue.kb.model.base import Match, Param, Provenanced, Strict

FapRef = Union[int, str]
"""A FAP by number (3-68) or by canonical MPEG-4 name (open_jaw, raise_l_cornerlip, ...)."""


class Action(Strict):
    """A facial action (a FACS action unit) as a set of FAP values at full intensity."""

    faps: dict[str, int]
    """FAP name -> value in FAPU at intensity 1."""
    region: Literal["brows", "eyes", "mouth", "cheeks", "nose", "head", "jaw"]
    """The face region the action moves (used by the display thresholds of paper §4)."""
    comment: Optional[str] = None


class Actions(Provenanced):
    """Action units -> FAPs (expressions/actions.yaml)."""

    actions: dict[str, Action]


class Expression(Strict):
    """A meaning's facial expression: weighted actions and/or direct FAPs, with its temporal defaults (§3-5)."""

    actions: dict[str, float] = {}
    """action unit -> intensity (FACS weight, 0-1)."""
    faps: dict[str, int] = {}
    """Direct FAP values (FAPU) added to the actions."""
    onset: Optional[float] = Field(default=None, ge=0)
    """Default onset time (s); falls back to the library default."""
    offset: Optional[float] = Field(default=None, ge=0)
    """Default offset time (s)."""
    thresholds: dict[str, float] = {}
    """action unit or region -> minimum intensity at which it is displayed (paper §4: a lightly felt
    emotion shows only some movements)."""
    emotion: Optional[str] = None
    """The lip emotion this expression hands to the lip model (for affects)."""
    source: str
    """Where the expression comes from."""
    comment: Optional[str] = None


class Library(Provenanced):
    """The expression library (expressions/library.yaml): meaning -> expression."""

    default_onset: float = Field(ge=0)
    """Onset constant (s) of the previous APML (paper §5), used when an expression gives none."""
    default_offset: float = Field(ge=0)
    """Offset constant (s)."""
    expressions: dict[str, Expression]


class ApmlMeaning(Strict):
    """Which meaning an APML tag (with an attribute value) selects."""

    tag: str
    """APML element name."""
    attribute: Optional[str] = None
    """Attribute that selects the meaning; null: the tag itself has the meaning."""
    values: dict[str, Optional[str]] = {}
    """attribute value -> meaning (null: no facial signal). Empty with `attribute` set: the value itself
    names the meaning (affect="joy" -> joy)."""
    meaning: Optional[str] = None
    """The meaning when `attribute` is null."""


class ApmlEvent(Strict):
    """Which behaviour event an APML tag (with an attribute value) raises: the agent's style decides
    what blinks, gaze and head do at it (expressions/styles/)."""

    tag: str
    attribute: Optional[str] = None
    """Attribute that selects the event; null: the tag itself raises `event`."""
    values: dict[str, Optional[str]] = {}
    """attribute value -> event (null: none)."""
    event: Optional[str] = None
    """The event when `attribute` is null."""
    at: Literal["start", "end", "accent"] = "start"
    """When it happens: the tag's start, its end, or its pitch accent (the first stressed vowel in it)."""


class NoSignal(Strict):
    """An APML function with no agreed facial signal, said explicitly (never a silent gap)."""

    tag: str
    attribute: Optional[str] = None
    values: Optional[list[str]] = None
    """The attribute values concerned (null: every value)."""
    why: str
    """Why there is no signal (what the sources say, or fail to)."""


class Apml(Provenanced):
    """APML vocabulary -> meanings (expressions/apml.yaml)."""

    meanings: list[ApmlMeaning]
    events: list[ApmlEvent] = []
    """APML functions that raise behaviour events (turn allocation, accents, boundaries)."""
    no_signal: list[NoSignal] = []
    """APML functions that deliberately show nothing, with the reason."""


class LipFap(Strict):
    """One labial parameter driving FAPs: FAP value = gain x parameter (mm)."""

    param: Param
    faps: list[FapRef]
    gain: float
    """FAPU per mm; the sign follows the MPEG-4 direction of the FAP."""


Policy = Literal["speech", "lips", "expression", "add", "max"]


class Tension(Strict):
    """A base tension of the lips while speaking (issue 30 item 3): FAPU added to FAPs on every speech
    frame, faded in and out with the `speech` policy's crossfade."""

    faps: dict[str, float]
    """FAP name -> FAPU added while speaking (positive lowers a lower_t_* point)."""
    source: str
    """Where the numbers come from."""


class Speaking(Strict):
    """When the lip model owns the mouth (the `speech` policy): inside every stretch of speech, and for
    `crossfade` seconds beyond its edges, where an expression's mouth fades back in."""

    crossfade: float = Field(ge=0, le=1)
    """Seconds over which the expression's mouth returns after speech (and fades out before it)."""
    source: str
    """Where the number comes from."""
    tension: Optional[Tension] = None
    """The outer lips' base tension while speaking, on the same speaking curve."""


class Priority(Strict):
    """Speech-over-expression priority of the segments that match (0 = expression only, 1 = speech only)."""

    when: Match
    value: float = Field(ge=0, le=1)


class Region(Strict):
    """FAPs of one face region (brows, eyelids, ...) that co-occurring expressions share by rank: a weaker
    function's expression shows by as much as its envelope exceeds the stronger ones' (its values x
    max(0, its envelope - the largest stronger envelope))."""

    faps: list[FapRef]
    order: list[str]
    """Communicative functions, strongest first (affect, certainty, belief-relation, emphasis, performative,
    or a behaviour: blink, gaze, head); unlisted ones rank last, together."""
    source: str
    """Why this order."""


class Contour(Strict):
    """A lip's inner and outer contour points (FAPs in MNS, + towards the other lip for the outer one
    relative to the inner: lower_t_* down, raise_b_* up) and the lip's thickness between them."""

    inner: FapRef
    outer: FapRef
    thickness: float = Field(gt=0)
    """mm between the inner and the outer point in the neutral face."""


class Contours(Strict):
    """The outer contour never passes inside the inner one (issue 30): outer - inner <= (thickness -
    min_lip) / MNS for every pair, the outer point held back where a composition would cross."""

    min_lip: float = Field(ge=0)
    """mm a lip keeps however hard it is pressed."""
    mns_mm: float = Field(gt=0)
    """The neutral face's mouth-nose separation (mm): MNS = mns_mm / 1024."""
    pairs: list[Contour]
    source: str


class Face(Provenanced):
    """Lip parameters -> FAPs, and how lips and expressions compose (expressions/face.yaml)."""

    lips: list[LipFap]
    """The lip FAP mapping (paper §6: the 7 parameters drive the MPEG-4 lip and jaw FAPs)."""
    overlap: Literal["max", "add", "last"] = "max"
    """How overlapping expressions combine on one FAP: max (largest magnitude), add, last (innermost tag)."""
    mouth: dict[str, Policy] = {}
    """FAP name -> how an expression's value combines with the lip model's: speech (the lip model alone
    while speaking, the expression outside speech: `speaking`), lips (the expression attenuated by the
    speech priority), expression, add, max. FAPs not listed: `default`."""
    regions: dict[str, Region] = {}
    """Face regions whose FAPs co-occurring expressions share by the rank of their function (issue 30):
    anger's frown keeps the brows at its apex, a belief relation's raise shows where anger is absent."""
    contours: Optional[Contours] = None
    """Lip contour pairs that must not cross (applied after composition)."""
    speaking: Optional[Speaking] = None
    """The crossfade of the `speech` policy (required when a FAP uses it)."""
    priority: list[Priority] = []
    """Speech priority per segment, first match wins (pauses and unmatched segments: 0); interpolated
    between segment centres."""
    default: Policy = "add"
    closure_classes: list[str] = []
    """Phoneme classes whose segments force the lips policy on every lip FAP (closures are never lost)."""

"""Models of the avatar mappings (expressions/targets/): how the lip parameters and the face FAPs become
ARKit blendshape weights, and how phonemes and lip shapes become visemes and mouth cues."""

from __future__ import annotations

from typing import Literal, Optional, Union

from pydantic import Field

from moue.kb.model.base import Compare, Provenanced, Strict


class Gate(Strict):
    """A term counts only on the frames where this source is within the bounds."""

    source: str = Field(alias="from")
    """A source, as in a term's `from`."""
    below: Optional[float] = None
    above: Optional[float] = None


class Term(Strict):
    """One contribution to a control: gain x (source - offset), added to the control's other terms;
    the sum is clamped to 0..1."""

    id: str
    """Rule id (shown by `moue explain --control`)."""
    source: str = Field(alias="from")
    """A lip parameter (ULH LLH JAW LW UP LP CR, mm), `opening` (ULH + LLH, mm; negative = compression),
    `protrusion` ((UP + LP) / 2, mm), or a FAP name (FAPU). A lip parameter is read from the FAP that
    expressions/face.yaml drives with it (divided by its gain), so a mapping works from a .fap file too."""
    gain: float
    offset: float = 0.0
    gate: Optional[Gate] = None


class Arkit(Provenanced):
    """ARKit's 52 blendshapes from the face (expressions/targets/arkit.yaml)."""

    controls: dict[str, list[Term]]
    """ARKit blendshape (lower camel case) -> its terms."""


class Variant(Strict):
    """A mouth cue chosen by the lip opening at the phone's widest frame (mm, ULH + LLH)."""

    min: float
    cue: str


class ShapeRule(Strict):
    """A mouth cue from the lip shape alone (no phonemes: a .fap input): every bound must hold."""

    id: str
    cue: str
    when: dict[str, Compare] = {}
    """ARKit control -> bounds on its weight (0..1)."""


class Cues(Provenanced):
    """Visemes and mouth cues (expressions/targets/cues.yaml)."""

    pause: str
    """The Oculus viseme of pauses and of the gaps between timed phonemes."""
    min_hold: float = Field(gt=0, le=1)
    """Shortest cue (s); shorter ones merge into a neighbour, except the protected ones."""
    protected: list[str]
    """Oculus visemes never merged away (closures must be seen)."""
    languages: dict[str, dict[str, list[str]]]
    """language -> Oculus viseme -> the phonemes (base symbols) that show it."""
    rhubarb: dict[str, Union[str, list[Variant]]]
    """Oculus viseme -> Rhubarb shape, or shapes by lip opening (the first whose `min` the opening reaches)."""
    preston_blair: dict[str, str]
    """Rhubarb shape -> Preston Blair name (Moho .dat)."""
    polly: dict[str, str]
    """Oculus viseme -> Amazon Polly viseme letter."""
    talkinghead: dict[str, str]
    """Oculus viseme -> TalkingHead viseme string."""
    talkinghead_mouth: Literal["blendshapes", "visemes", "both"] = "blendshapes"
    """Which track of `--format talkinghead` moves the mouth: TalkingHead plays both, and together they open
    the mouth far wider than either (issue 31). blendshapes: the ARKit track carries moue's emotional lips
    (the visemes are left out); visemes: TalkingHead's own viseme shapes (the mouth blendshapes left out);
    both: as TalkingHead's speakAudio takes them, for an avatar without mouth blendshapes."""
    from_shapes: list[ShapeRule]
    """Rhubarb cue of a frame from its ARKit weights, first match (used when the phonemes are unknown)."""
    oculus_of_shape: dict[str, str]
    """Rhubarb shape -> Oculus viseme, for cues found from the lip shapes."""

"""Model of an agent's behaviour style (expressions/styles/*.yaml): blinks, gaze and head movement.

Paper §5: expressivity differs by modality; for gaze it names "length of mutual gaze, ratio of gaze
aversion and looking at". A style holds those numbers for one agent, so two agents can speak the
same text differently (`--style`). Every behaviour is a set of expression instances of the library
(onset/apex/offset, intensity), placed by the rules below; randomness is seeded (`--seed`).
"""

from __future__ import annotations

from typing import Literal, Optional, Union

from pydantic import Field, model_validator

from moue.kb.model.base import Provenanced, Strict


class Range(Strict):
    """A value drawn uniformly between min and max (seconds unless said)."""

    min: float = Field(ge=0)
    max: float = Field(ge=0)

    @model_validator(mode="after")
    def _ordered(self):
        if self.min > self.max:
            raise ValueError(f"min {self.min:g} is above max {self.max:g}")
        return self


class Period(Range):
    """A period drawn uniformly between min and max (s): above 0 (a sinusoid of period 0 is undefined)."""

    min: float = Field(gt=0)
    max: float = Field(gt=0)


class Rate(Strict):
    """Blinks per minute of speech: the mean the periodic blinks aim at, and the declared natural range."""

    mean: float = Field(gt=0, le=120)
    min: float = Field(ge=0)
    max: float = Field(gt=0, le=120)


class Blink(Strict):
    """Periodic blinks plus blinks on events (an accent, a phrase boundary)."""

    expression: str
    """The library meaning a blink shows (its upper-lid FAPs close the eye)."""
    rate: Rate
    spread: float = Field(ge=0, le=3)
    """Coefficient of variation of the interval between periodic blinks (log-normal intervals)."""
    min_interval: float = Field(gt=0)
    """No blink starts sooner than this after the previous one (s)."""
    closing: Range
    """Duration of the lid's fall (s): the instance's onset."""
    closed: Range
    """Time the eye stays shut (s): the apex."""
    opening: Range
    """Duration of the lid's rise (s): the offset."""
    on: dict[str, float] = {}
    """event -> probability of a blink at it (events of expressions/apml.yaml, and `pause`)."""
    suppress_above: float = Field(default=0.5, ge=0, le=1)
    """No blink where the expressions already close the upper lids by this fraction of a blink's closure."""


class GazeEvent(Strict):
    """What the gaze does at an event: look away from, or at, the listener for a time."""

    look: Literal["away", "at"]
    for_: float = Field(alias="for", gt=0)
    """Seconds the gaze holds (from the event's time; `at: end` events end there)."""
    p: float = Field(default=1.0, ge=0, le=1)
    """Probability that the event moves the gaze."""


class Gaze(Strict):
    """Mutual gaze and gaze aversion while speaking (paper §5's gaze expressivity)."""

    mutual_gaze: float = Field(gt=0)
    """Mean length of a look at the listener (s)."""
    aversion_ratio: float = Field(ge=0, lt=1)
    """Share of speaking time spent looking away; a look away lasts on average
    mutual_gaze x ratio / (1 - ratio)."""
    spread: float = Field(ge=0, le=3)
    """Coefficient of variation of the looks' lengths (log-normal)."""
    min_look: float = Field(gt=0)
    """Shortest look at or away (s)."""
    directions: dict[str, float]
    """library meaning (a gaze expression, look_*) -> weight of that direction among looks away."""
    amount: Union[float, Range]
    """Intensity of a look away (the look_* expressions are full eyeball turns at 1): one number, or a
    range each look draws from (wider looks turn the head too: `head`)."""
    shift: float = Field(gt=0)
    """Duration of a gaze shift (s): the onset and offset of a look away (its shortest, with `eye_speed`)."""
    eye_speed: Optional[float] = Field(default=None, gt=0)
    """Mean angular speed of the eyes in a gaze shift (degrees/s): a shift of A degrees takes A / eye_speed
    seconds (never less than `shift`)."""
    head: Optional["GazeHead"] = None
    """Eye-head coordination: the head takes the part of a wide look beyond `beyond` degrees."""
    on: dict[str, GazeEvent] = {}
    """event -> what the gaze does at it (turn-take: look away; turn-give: look at the listener)."""

    @model_validator(mode="after")
    def _amount(self):
        a = self.amount
        top = a if isinstance(a, (int, float)) else a.max
        if not 0 < top <= 1.5 or (not isinstance(a, (int, float)) and a.min <= 0):
            raise ValueError("amount must be above 0 and at most 1.5 (a range: both ends)")
        return self


class GazeHead(Strict):
    """The head joins a gaze shift wider than `beyond`: it turns by the part beyond, starting `lag` after the
    eyes, at `speed`; the eyes turn back in the head as it comes, so the gaze stays on its target."""

    beyond: float = Field(ge=0)
    """Degrees of gaze the eyes alone cover."""
    speed: float = Field(gt=0)
    """Mean angular speed of the head (degrees/s)."""
    lag: float = Field(ge=0)
    """The head starts this long after the eyes (s)."""


class Nod(Strict):
    """A head nod (down and back up) on an event, its apex at the event's time."""

    expression: str
    """The library meaning of the nod (head pitch down)."""
    amount: float = Field(gt=0, le=1.5)
    onset: float = Field(gt=0)
    apex: float = Field(ge=0)
    offset: float = Field(gt=0)
    on: dict[str, float] = {}
    """event -> probability of a nod at it."""


class Idle(Strict):
    """Small continuous head motion while the agent speaks: per axis, a sum of slow sinusoids."""

    amplitude: dict[Literal["head_pitch", "head_yaw", "head_roll"], float]
    """Peak angle per axis (AU = 1e-5 rad)."""
    period: Period
    """Period of each sinusoid (s), drawn per component."""
    components: int = Field(ge=1, le=8)
    fade: float = Field(ge=0)
    """Seconds over which the motion fades in at the start and out at the end."""


class Move(Strict):
    """A head movement on events: an instance of one of `expressions` (drawn by weight: a turn to the left
    or the right), its apex at the event's time."""

    expressions: dict[str, float]
    """library meaning -> weight of that movement."""
    amount: float = Field(gt=0, le=1.5)
    onset: float = Field(gt=0)
    apex: float = Field(ge=0)
    offset: float = Field(gt=0)
    on: dict[str, float] = {}
    """event -> probability of this movement at it."""


class Head(Strict):
    nod: Optional[Nod] = None
    moves: dict[str, Move] = {}
    """name -> a head movement on events (a boundary tone's head down or up, an accent's turn aside)."""
    idle: Optional[Idle] = None


class Style(Provenanced):
    """An agent's behaviour style (expressions/styles/NAME.yaml); `--style NAME` selects it."""

    description: str
    blink: Optional[Blink] = None
    gaze: Optional[Gaze] = None
    head: Optional[Head] = None
    sources: dict[str, str] = {}
    """behaviour or parameter -> where its numbers come from."""


Gaze.model_rebuild()

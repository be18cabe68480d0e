"""Shared pieces of the KB models: the strict base class, lip parameters, provenance, matches.

Models are pure data: no I/O, no compilation. ``extra="forbid"`` makes a
misspelt key an error; ``strict=True`` makes a string where a number belongs an error (no silent
coercion of "1.5"). Attribute docstrings become the JSON Schema descriptions (editor hover text).
"""

from __future__ import annotations

from typing import Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field

from moue.kb.model.names import PARAMS, RECORDED_EMOTIONS  # noqa: F401  (re-exported)

Param = Literal["ULH", "LLH", "JAW", "LW", "UP", "LP", "CR"]
Degree = Literal["strong", "mild", "weak"]
Influence = Literal["strong", "mild", "weak", "linear"]
PhonemeType = Literal["vowel", "consonant", "pause"]


class Strict(BaseModel):
    # Attribute docstrings become schema descriptions in moue/kb/tools/schemas.py (use_attribute_docstrings
    # would parse every class's source at each start: a third of a cold `moue animate`).
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, populate_by_name=True)


class Provenance(Strict):
    """Where the numbers of a table come from."""

    kind: Literal["measured", "published", "derived", "proposed"]
    """measured: recorded data; published: values printed in a source; derived: computed from other tables
    by a stated rule; proposed: a default chosen here, to be calibrated."""
    source: str
    """The source: a paper section, a reference file, a data set."""
    rule: Optional[str] = None
    """For derived values: the rule or command that produced them."""
    notes: Optional[str] = None
    """Anything a user of the table should know (licence, attribution, caveats)."""


NameOrList = Union[str, list[str]]


class Match(Strict):
    """Matches one segment. Every key given must hold (AND); a list means any of its members (OR)."""

    phoneme: Optional[NameOrList] = None
    """Phoneme symbol(s) of the language's inventory (base symbols, without the stress mark)."""
    class_: Optional[NameOrList] = Field(default=None, alias="class")
    """Phoneme class name(s) declared in the language manifest's `classes`."""
    type: Optional[PhonemeType] = None
    """vowel, consonant or pause."""
    stressed: Optional[bool] = None
    """true: only stressed vowels; false: only unstressed segments."""
    not_: Optional["Match"] = Field(default=None, alias="not")
    """The segment must NOT match this."""


class Compare(Strict):
    """A numeric comparison on a parameter value; every bound given must hold."""

    gt: Optional[float] = None
    ge: Optional[float] = None
    lt: Optional[float] = None
    le: Optional[float] = None


class Provenanced(Strict):
    """A KB file whose numbers carry provenance."""

    provenance: Provenance
    """Where this file's numbers come from (measured, published, derived by a stated rule, proposed)."""

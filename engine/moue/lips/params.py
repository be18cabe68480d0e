"""The parameter models of the lip passes' methods (validated with rules/pipeline.yaml; the table of
passes in registry.py names them, with their defaults, so running a pipeline needs no pydantic)."""

from __future__ import annotations

from typing import Literal

from moue.kb.model.base import Strict


class NoParams(Strict):
    """This method takes no parameters."""


class HermiteParams(Strict):
    tangents: Literal["monotone", "zero"] = "monotone"
    """monotone: Fritsch-Carlson (no overshoot); zero: flat at every key point (Greta TCB, tension 1)."""
    closures: list[str] = []

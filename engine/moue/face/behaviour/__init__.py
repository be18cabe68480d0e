"""A face that behaves while it speaks: blinks, gaze and head movement from an agent style
(expressions/styles/*.yaml), in one pass after the expressions of the tags (paper §5: an agent's
expressivity differs by modality; its gaze has a mutual-gaze length and an aversion ratio).

The pass: events (the document's turn allocation, theme/rheme, accents, boundaries; the speech's
pauses) -> blinks, looks away, nods as expression instances (they compose with the tags' expressions
by the face's overlap policy, and `moue explain` names each with its style rule) + the idle head
motion and the head's part of wide gaze shifts (eye-head coordination), small continuous tables added
to the face. Randomness comes from `--seed` alone.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.faptable import FapTable

NONE = "none"          # --style none: no behaviours (the face moves only with the tags)
DEFAULT = "default"


@dataclass
class Behaviour:
    style: str                      # the style's name (or file)
    instances: list                 # blinks, looks, nods; each Instance.rule is its key path in the style
    idle: Optional[FapTable]        # the idle head motion (added to the face)
    origin: Callable                # key path -> "file:line" (reads the style's YAML positions when asked)
    gaze_head: Optional[FapTable] = None    # the head's part of wide looks and the eyes' return (added too)

    def added(self) -> Optional[FapTable]:
        """What the behaviours add to the face: the idle motion and the gaze's head part."""
        return added(self.idle, self.gaze_head)

    def extras(self) -> list:
        """The tables `added` sums, for compose to add FAP by FAP (no summed table of an hour)."""
        return [t for t in (self.idle, self.gaze_head) if t is not None]


def resolve_style(kb, ref: Optional[str]):
    """(name, model, origin) of --style: a style of the KB by name, or a YAML file; None for `none`."""
    ref = DEFAULT if ref is None else ref
    if ref == NONE:
        return None
    if ref in kb.styles:
        rel = kb.styles[ref]                  # positions only when explain asks (no YAML parse per run)
        return ref, kb.models[rel], lambda loc: _origin(kb.docs[rel], rel, loc)
    path = Path(ref)
    if path.suffix.lower() in (".yaml", ".yml") and path.is_file():
        from moue.kb.load.full import KINDS
        from moue.kb.load.schema_errors import validate_doc
        from moue.kb.load.yamlload import load_file
        from moue.io.atomic import note_read
        note_read(path, f"the style {path}")
        doc = load_file(path, str(path))
        fields = {f.alias or n for n, f in KINDS["style"].model_fields.items()}
        if not isinstance(doc.data, dict) or not fields & set(doc.data):
            # not a style at all (a symlink to any file): say so without quoting any of it (issue 29, SEC7)
            raise MoueError(Problem(str(path), NOWHERE, 0, "KB012", "not an agent style: a style is a mapping with "
                                    f"the keys {', '.join(sorted(fields))} (docs/apml.md, Behaviours)"), exit_code=2)
        model, errs = validate_doc(doc, KINDS["style"])
        if errs:
            raise MoueError(errs)
        _check_external(kb, model, doc, str(path))
        from moue.kb.load.snapshot import runtime_model
        return str(path), runtime_model(model), lambda loc: _origin(doc, str(path), loc)
    if ref not in kb.styles and ref == DEFAULT:
        return None                                     # a KB without styles: no behaviours
    have = ", ".join(sorted(kb.styles) + [NONE])
    raise MoueError(Problem("--style", NOWHERE, 0, "IN010", f"unknown style '{ref}' (this KB has {have}; or give a "
                            "style .yaml file)" + did_you_mean(ref, list(kb.styles) + [NONE])), exit_code=2)


def _origin(doc, rel: str, loc: tuple) -> str:
    try:
        line, _ = doc.pos.value(loc)
    except (KeyError, IndexError, TypeError):
        line = 1
    return f"{rel}:{line}"


def _check_external(kb, model, doc, path: str) -> None:
    """A style file from outside the KB names the KB's expressions and events: check them the same way."""
    from moue.kb.check.styles import check_style
    problems = check_style(kb, model, path, doc)
    if problems:
        raise MoueError(problems)


def behave(kb, style_ref, seed: int, utt, spans, instances, fps: float, n_frames: int) -> Optional[Behaviour]:
    """The behaviours of one animation (None with --style none)."""
    resolved = resolve_style(kb, style_ref)
    if resolved is None:
        return None
    name, style, origin = resolved
    from moue.face.behaviour.blinks import blinks
    from moue.face.behaviour.events import all_events
    from moue.face.behaviour.gaze import coordination, looks
    from moue.face.behaviour.head import idle, moves, nods
    events = all_events(kb, spans, utt)
    out = blinks(kb, style, utt, events, instances, fps, n_frames, seed)
    joins: list = []
    out += looks(kb, style, utt, events, fps, seed, joins)
    out += nods(kb, style, events, fps, seed)
    out += moves(kb, style, events, fps, seed)
    return Behaviour(name, out, idle(style, n_frames, fps, seed, utt.duration), origin,
                     coordination(style, joins, n_frames, fps))


def added(a: Optional[FapTable], b: Optional[FapTable]) -> Optional[FapTable]:
    """The sum of two tables of the same frames (either may be None)."""
    if a is None or b is None:
        return a if b is None else b
    import numpy as np
    nums = sorted(set(a.used) | set(b.used))
    return FapTable(nums, np.array([a.row(n) + b.row(n) for n in nums]))

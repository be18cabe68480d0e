"""KB values that reach another program, each with the one strict pattern it must match (issue 29, SEC2).

A value a KB file names may end up in Festival's Scheme (a voice function is called by name), in
espeak-ng's voice lookup (a name is a file below espeak-ng's voices folder), in a codec lookup or in an
error message that tells the user what to `apt-get install`. None of these is quoted text the other
program reads as data only, so the schema refuses everything but the plain names those programs use:
`moue validate` reports anything else at its line and column, and the code that passes a value on checks
it again with the same pattern (`require`), so a value that did not come through validation (a cached
snapshot, the Python API) cannot slip through either.
"""

from __future__ import annotations

import codecs
import re
from typing import Annotated

from pydantic import AfterValidator, Field

from moue.errors import NOWHERE

# name -> (pattern, what it is, an example): the whole of what may reach another program
PATTERNS: dict[str, tuple[re.Pattern, str, str]] = {
    # Festival's voices are Scheme functions named voice_<name> (festival/lib/voices.scm)
    "festival_voice": (re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,63}"),
                       "a Festival voice is the name of its Scheme function (letters, digits and _)",
                       "voice_lp_diphone"),
    # espeak-ng voice names and identifiers: 'it', 'en-gb', 'en-us', 'roa/it', 'gmw/en-GB-x-rp'
    "espeak_voice": (re.compile(r"[A-Za-z0-9][A-Za-z0-9_+\-]{0,31}(/[A-Za-z0-9][A-Za-z0-9_+\-]{0,31})?"),
                     "an espeak-ng voice is a name or identifier as `espeak-ng --voices` lists it "
                     "(letters, digits, - + _, one optional family/ prefix)", "en-gb"),
    # Debian package names (Debian Policy §5.6.1)
    "debian_package": (re.compile(r"[a-z0-9][a-z0-9+.\-]{1,62}"),
                       "a Debian package name (lower-case letters, digits, + - .)", "festvox-italp16k"),
}


class UnsafeValue(ValueError):
    pass


def check(kind: str, value: str) -> str:
    """``value`` when it matches the pattern of ``kind``; UnsafeValue (a ValueError: pydantic reports it
    located) otherwise."""
    pattern, what, example = PATTERNS[kind]
    if not isinstance(value, str) or pattern.fullmatch(value) is None:
        raise UnsafeValue(f"{what}, e.g. {example}")
    return value


def check_encoding(value: str) -> str:
    """A text encoding Python can write (festival.encoding): 'rot13' is a codec but not a text encoding."""
    try:
        info = codecs.lookup(value)
        ok = getattr(info, "_is_text_encoding", True)
    except (LookupError, TypeError):
        ok = False
    if not ok or not re.fullmatch(r"[A-Za-z0-9_\-]{1,32}", value):
        raise UnsafeValue("not a text encoding Python knows (latin-1, utf-8, iso8859-2, ...)")
    return value


def require(kind: str, value: str, path: str, key: str) -> str:
    """The run-time check before a value is handed to another program: a located error, never the call."""
    from moue.errors import MoueError, Problem
    try:
        return check_encoding(value) if kind == "encoding" else check(kind, value)
    except UnsafeValue as exc:
        shown = repr(value) if len(repr(value)) <= 40 else repr(value)[:37] + "..."
        raise MoueError(Problem(path, NOWHERE, 0, "KB012", f"{key}: {exc}, got {shown}"), exit_code=2) from None


def _typed(kind: str):
    """The pydantic type of a value of ``kind``: checked by ``check``, with its pattern in the editor schema."""
    return Annotated[str, AfterValidator(lambda v: check(kind, v)),
                     Field(json_schema_extra={"pattern": f"^{PATTERNS[kind][0].pattern}$"})]


FestivalVoice = _typed("festival_voice")
EspeakVoice = _typed("espeak_voice")
DebianPackage = _typed("debian_package")
TextEncoding = Annotated[str, AfterValidator(check_encoding)]

"""Problems (located errors and warnings) and the catalogue of their codes.

Error text is an API: tests pin it, tools parse it. Every problem renders as
``PATH:LINE:COL: CODE message`` (one line), sorted by file and line; a problem with a command-line
argument renders as ``--option: CODE message`` (no file position). The codes are documented in
docs/errors.md; a test checks that the catalogue and the document agree.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from typing import Iterable

# code -> (severity, one-line meaning). KB* = knowledge base, IN* = user input, W* = lint warnings.
CATALOGUE: dict[str, tuple[str, str]] = {
    "KB001": ("error", "YAML syntax error"),
    "KB002": ("error", "duplicate key in a mapping"),
    "KB003": ("error", "a file the knowledge base names is missing or unreadable"),
    "KB010": ("error", "unknown key (not in the file's schema)"),
    "KB011": ("error", "required key missing"),
    "KB012": ("error", "value of the wrong type or out of its allowed range"),
    "KB020": ("error", "unknown phoneme"),
    "KB021": ("error", "unknown phoneme class"),
    "KB022": ("error", "unknown lip parameter"),
    "KB023": ("error", "unknown FAP"),
    "KB024": ("error", "unknown pass, or passes in an order whose inputs are not produced earlier"),
    "KB025": ("error", "unknown emotion"),
    "KB026": ("error", "unknown expression or action unit"),
    "KB027": ("error", "viseme table does not cover a phoneme and declares no fallback"),
    "KB028": ("error", "emotion matrix malformed (shape, range, or recorded emotion without 1 in its own row)"),
    "KB029": ("error", "inconsistent definition (e.g. a class member or symbol defined twice)"),
    "KB030": ("error", "unknown language"),
    "KB031": ("error", "malformed pronunciation-lexicon entry (fields, letters, stress)"),
    "KB032": ("error", "unknown avatar control, viseme, mouth cue or mapping source (expressions/targets/)"),
    "KB033": ("error", "dialect: `extends` names no language of the KB (or a loop), or `remove` names no rule of the language"),
    "W101": ("warning", "phoneme class defined but never used"),
    "W102": ("warning", "duplicate rule id"),
    "W103": ("warning", "rule shadowed by an earlier rule with the same conditions"),
    "W104": ("warning", "viseme or context missing from a table; the declared fallback is used"),
    "W105": ("warning", "phoneme has no viseme of its own in an emotion table; neutral is used"),
    "W106": ("warning", "language has no mouth-cue classes in expressions/targets/cues.yaml; its cues come from the lip shapes"),
    "W107": ("warning", "APML communicative function with no mapping in expressions/apml.yaml (no meaning, event or declared no_signal)"),
    "W108": ("warning", "a source: / rule: / notes: text cites a document, section or KB file that does not exist"),
    "W110": ("warning", "espeak-ng spoke a sound the language's inventory lacks; its symbol map reads it as another phoneme"),
    "IN001": ("error", "input file unreadable or empty, or an output that cannot be written"),
    "IN002": ("error", "malformed line or value in an input file (a timing file, a timeline, a batch manifest)"),
    "IN003": ("error", "unknown phoneme symbol in the input"),
    "IN004": ("error", "overlapping, negative or empty time interval"),
    "IN005": ("error", "text cannot be converted to phonemes (character outside the alphabet)"),
    "IN006": ("error", "APML document malformed, unsafe or not valid"),
    "IN007": ("error", "bad attribute value in an APML tag"),
    "IN008": ("error", "requested tier missing from a TextGrid"),
    "IN009": ("error", "an external program failed or is missing (Festival, espeak-ng, ffmpeg): exit 1"),
    "IN010": ("error", "bad command-line value or API option (unknown emotion, qualifier, format, output name, ...): exit 2"),
    "IN011": ("error", "the animation leaves a face's range (a FAP beyond its limit, or not a number): the document's intensities or a KB value"),
}


def line_col(text: str, offset: int) -> tuple[int, int]:
    """The 1-based line and column of character ``offset`` of ``text``."""
    return text.count("\n", 0, offset) + 1, offset - (text.rfind("\n", 0, offset) + 1) + 1


def printable(text: str) -> str:
    """``text`` with its control and separator characters escaped (\\n, \\t, \\x1b, \\u2028): a file name
    printed in a message or a summary line stays on its line and cannot move the terminal's cursor."""
    import unicodedata
    if text.isprintable():
        return text
    return "".join(ch if ch.isprintable() or ch == " " or unicodedata.category(ch) not in ("Cc", "Cf", "Zl", "Zp")
                   else ch.encode("unicode_escape").decode("ascii") for ch in text)


NOWHERE = 0          # the line of a problem without a position


@dataclass(frozen=True, order=True)
class Problem:
    """One located problem. Ordering = file, line, column (the order they are printed in). Line 0 (NOWHERE)
    is a problem of a file as a whole, or of a file named on the command line (an output), which has no
    position: it prints as `path: CODE message`, never as a made-up 1:1 (issue 32 item 5)."""

    path: str
    line: int
    col: int
    code: str
    message: str = field(compare=True)

    @property
    def severity(self) -> str:
        return CATALOGUE.get(self.code, ("error", ""))[0]

    def render(self) -> str:
        # one line, always: a message quoting a parser's multi-line text or a label with a newline is folded,
        # and a file name with a newline or a tab in it is shown escaped (issue 29, UN9)
        message = re.sub(r"\s*[\r\n]+\s*", " / ", self.message.strip())
        path = printable(self.path)
        if self.line == NOWHERE or (path.startswith(("--", "moue")) and (self.line, self.col) == (1, 1)):
            return f"{path}: {self.code} {message}"           # a command-line argument, not a file position
        return f"{path}:{self.line}:{self.col}: {self.code} {message}"

    def as_dict(self) -> dict:
        nowhere = self.line == NOWHERE
        return {"path": self.path, "line": None if nowhere else self.line, "col": None if nowhere else self.col,
                "code": self.code,
                "severity": self.severity, "message": self.message}


class MoueError(Exception):
    """A user-facing error: one or more located problems. The CLI prints them and exits 1."""

    def __init__(self, problems: Iterable[Problem] | Problem, exit_code: int = 1):
        if isinstance(problems, Problem):
            problems = [problems]
        self.problems = sorted(problems)
        self.exit_code = exit_code
        super().__init__("\n".join(p.render() for p in self.problems))


def usage(where: str, message: str, code: str = "IN010") -> MoueError:
    """A usage error (exit code 2) of a command-line value or API option ``where`` ("--fps", "moue
    animate"): it has no position in any file."""
    return MoueError(Problem(where, NOWHERE, 0, code, message), exit_code=2)


def did_you_mean(name: str, options: Iterable[str]) -> str:
    """`` did you mean 'X'?`` when a close option exists, else an empty string."""
    close = difflib.get_close_matches(str(name), [str(o) for o in options], n=1, cutoff=0.6)
    return f"; did you mean '{close[0]}'?" if close else ""


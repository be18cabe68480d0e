"""Safe APML parsing (lxml) and the document's plain text with each tag's character span.

Safety (docs/sources.md#safe-xml): the file size is capped before parsing; the parser never resolves entities,
never loads a DTD (the document's DOCTYPE is ignored, so Festival-style documents are accepted) and
never touches the network; libxml2's limits (no huge_tree) stop deep nesting; any entity declaration
or entity reference is refused. Validation is moue's own vocabulary (apml/vocabulary.py), located.
"""

from __future__ import annotations

import os

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from lxml import etree

from moue.apml.vocabulary import EMPTY_TAGS, EXPRESSIVITY, TAGS
from moue.errors import NOWHERE, MoueError, Problem, did_you_mean, line_col

MAX_BYTES = 8 * 1024 * 1024        # 8 MB of APML is about 20 hours of speech
PERCENT = re.compile(r"^\s*(\d+(?:\.\d+)?)\s*%\s*$")


@dataclass
class Tag:
    name: str
    attrs: dict[str, str]
    char_start: int
    char_end: int
    line: int
    depth: int
    parent: Optional["Tag"] = None
    expressivity: dict = field(default_factory=dict)   # parsed delay, duration, onset, offset, intensity


@dataclass
class ApmlDoc:
    path: str
    text: str
    tags: list[Tag]
    pauses: list[tuple[int, float]]       # (char position, seconds) from <pause sec=..>
    boundaries: list[int]                 # char positions of <boundary/>
    lines: list[str] = field(default_factory=list)   # source lines, for columns in later messages
    lang: Optional[str] = None            # xml:lang (or lang) of the root element

    def col(self, line: int, needle: str) -> int:
        return _col(self.lines, line, needle)

    def file_position(self, line: int, col: int) -> tuple[int, int] | None:
        """(line, col) in the file of a position given in the extracted text, or None if unknown."""
        offsets = _text_offsets("\n".join(self.lines), self.text)
        if offsets is None:
            return None
        starts = [0]
        for ln in self.text.split("\n")[:-1]:
            starts.append(starts[-1] + len(ln) + 1)
        if not 1 <= line <= len(starts):
            return None
        i = starts[line - 1] + col - 1
        if not 0 <= i < len(offsets):
            return None
        src = "\n".join(self.lines)
        at = offsets[i]
        return line_col(src, at)

    def relocate(self, exc: MoueError) -> MoueError:
        """The problems of the extracted text (speech: IN005) moved to their positions in the file."""
        moved = []
        for p in exc.problems:
            pos = self.file_position(p.line, p.col) if p.path == self.path else None
            moved.append(Problem(p.path, *pos, p.code, p.message) if pos else p)
        exc.problems = sorted(moved)
        return exc


def _text_offsets(src: str, text: str) -> list[int] | None:
    """For each character of the document's text, its offset in the source: markup, comments and PIs are
    skipped, character references count at their '&'. None when the scan does not give the same text."""
    import html
    start = src.find("<apml")
    if start < 0:
        return None
    i = src.find(">", start) + 1
    out: list[int] = []
    chars: list[str] = []
    n = len(src)
    ends = {"<!--": "-->", "<![CDATA[": "]]>", "<?": "?>"}
    while i < n:
        c = src[i]
        opener = next((o for o in ends if src.startswith(o, i)), None)
        if opener is not None:
            end = src.find(ends[opener], i)
            if end < 0:
                return None                      # (lxml parsed it, so this does not happen)
            if opener == "<![CDATA[":
                for k in range(i + 9, end):
                    out.append(k)
                    chars.append(src[k])
            i = end + len(ends[opener])
        elif c == "<":
            quote = None
            while i < n and (src[i] != ">" or quote):
                if src[i] in "\"'":
                    quote = None if quote == src[i] else (quote or src[i])
                i += 1
            i += 1
        elif c == "&":
            end = src.find(";", i)
            if end < 0:
                return None
            chars.append(html.unescape(src[i:end + 1]))
            out.append(i)
            i = end + 1
        else:
            out.append(i)
            chars.append(c)
            i += 1
    return out[:len(text)] if "".join(chars)[:len(text)] == text else None


def _col(lines: list[str], line: int, needle: str) -> int:
    if 1 <= line <= len(lines):
        i = lines[line - 1].find(needle)
        if i >= 0:
            return i + 1
    return 1


XML_LANG = "{http://www.w3.org/XML/1998/namespace}lang"


def parse_apml(path: Path | str, data: Optional[bytes] = None) -> ApmlDoc:
    shown = str(path)
    if data is None:
        try:
            with open(path, "rb") as fh:
                size = os.fstat(fh.fileno()).st_size
                if size > MAX_BYTES:
                    raise MoueError(Problem(shown, NOWHERE, 0, "IN006", f"document is {size / 2**20:.0f} MB; moue reads "
                                            f"APML documents up to {MAX_BYTES // 2**20} MB"))
                data = fh.read(MAX_BYTES + 1)         # never more than the cap, whatever the file grows to
        except FileNotFoundError:
            raise MoueError(Problem(shown, NOWHERE, 0, "IN001", "file not found")) from None
        except OSError as exc:
            raise MoueError(Problem(shown, NOWHERE, 0, "IN001", f"cannot read file: {exc.strerror}")) from None
    if len(data) > MAX_BYTES:
        raise MoueError(Problem(shown, NOWHERE, 0, "IN006", f"document is larger than {MAX_BYTES // 2**20} MB"))
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, dtd_validation=False,
                             huge_tree=False, remove_comments=True, remove_pis=True)
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        line, col = exc.position
        msg = re.sub(r", line \d+, column \d+$", "", exc.msg)
        if "entity" in msg.lower() or "Entity" in msg:
            msg = f"{msg} (entities are not allowed in APML)"
        raise MoueError(Problem(shown, line or 1, col or 1, "IN006", f"malformed XML: {msg}")) from None
    tree = root.getroottree()
    dtd = tree.docinfo.internalDTD
    if dtd is not None and any(True for _ in dtd.iterentities()):
        raise MoueError(Problem(shown, 1, 1, "IN006", "entity declarations are not allowed in APML (refused, "
                                "nothing was read)"))
    for ent in root.iter(etree.Entity):
        raise MoueError(Problem(shown, ent.sourceline or 1, 1, "IN006", f"entity reference '{ent.text}' is not "
                                "allowed in APML (refused, nothing was read)"))
    lines = data.decode("utf-8", "replace").splitlines()
    if root.tag != "apml":
        raise MoueError(Problem(shown, root.sourceline or 1, 1, "IN006", f"the root element must be <apml>, not <{root.tag}>"))
    doc = ApmlDoc(shown, "", [], [], [], lines)
    problems: list[Problem] = []
    parts: list[str] = []
    pos = 0

    def walk(el, depth: int, parent: Optional[Tag]):
        nonlocal pos
        name = el.tag if isinstance(el.tag, str) else None
        line = el.sourceline or 1
        if name not in TAGS:
            problems.append(Problem(shown, line, _col(lines, line, f"<{name}"), "IN006",
                                    f"unknown tag <{name}>" + did_you_mean(name, TAGS)))
            return
        allowed = TAGS[name]
        attrs = dict(el.attrib)
        if el is root:              # the document's language: xml:lang (or lang) on <apml>
            lang = attrs.pop(XML_LANG, None) or attrs.pop("lang", None)
            if lang is not None:
                doc_lang[0] = lang.strip()
        for k, v in attrs.items():
            if k not in allowed:
                problems.append(Problem(shown, line, _col(lines, line, f"{k}="), "IN007",
                                        f"<{name}> has no attribute '{k}'" + did_you_mean(k, allowed)))
            elif isinstance(allowed[k], tuple) and v not in allowed[k]:
                problems.append(Problem(shown, line, _col(lines, line, f"{k}="), "IN007",
                                        f"<{name} {k}=\"{v}\">: not one of {', '.join(allowed[k])}"
                                        + did_you_mean(v, allowed[k])))
        tag = Tag(name, attrs, pos, pos, line, depth, parent)
        tag.expressivity = _expressivity(attrs, shown, line, lines, problems, name)
        if name == "pause":
            try:
                sec = float(attrs.get("sec", ""))
                if not 0 <= sec <= 60:
                    raise ValueError
                doc.pauses.append((pos, sec))
            except ValueError:
                problems.append(Problem(shown, line, _col(lines, line, "sec="), "IN007",
                                        f"<pause sec=\"{attrs.get('sec', '')}\">: sec must be a number of seconds "
                                        "between 0 and 60"))
        if name == "boundary":
            doc.boundaries.append(pos)
        if name in EMPTY_TAGS and (len(el) or (el.text or "").strip()):
            problems.append(Problem(shown, line, 1, "IN006", f"<{name}> must be empty"))
        if el.text:
            parts.append(el.text)
            pos += len(el.text)
        for child in el:
            walk(child, depth + 1, tag if name != "apml" else None)
            if child.tail:
                parts.append(child.tail)
                pos += len(child.tail)
        tag.char_end = pos
        if name != "apml":
            doc.tags.append(tag)

    doc_lang: list[Optional[str]] = [None]
    walk(root, 0, None)
    if problems:
        raise MoueError(problems)
    doc.lang = doc_lang[0]
    doc.text = "".join(parts)
    doc.tags.sort(key=lambda t: (t.char_start, t.depth))
    return doc


def _expressivity(attrs, path, line, lines, problems, name) -> dict:
    """The paper's five attributes (§5), checked: delay/duration 'P%', onset/offset frames, intensity."""
    out: dict = {}

    def bad(key, why):
        problems.append(Problem(path, line, _col(lines, line, f"{key}="), "IN007",
                                f"<{name} {key}=\"{attrs[key]}\">: {why}"))

    for key in ("delay", "duration"):
        if key in attrs:
            m = PERCENT.match(attrs[key])
            if not m:
                bad(key, "must be a percentage such as \"40%\"")
                continue
            p = float(m.group(1))
            if key == "delay" and p > 100:
                bad(key, "a delay is a percentage of the tag's speech time, 0% to 100%")
            elif key == "duration" and not 0 < p <= 1000:
                bad(key, "a duration is a percentage of the default duration, above 0% and at most 1000%")
            else:
                out[key] = p / 100.0
    for key in ("onset", "offset"):
        if key in attrs:
            try:
                n = int(attrs[key].strip())
                if n < 0:
                    raise ValueError
                out[key] = n
            except ValueError:
                bad(key, "must be a whole number of animation frames >= 0 (0 = the default constant)")
    if "intensity" in attrs:
        try:
            x = float(attrs["intensity"])
            if not 0 <= x <= 10 or x != x:
                raise ValueError
            out["intensity"] = x
        except ValueError:
            bad("intensity", "must be a number between 0 and 10 (1 = the library's expression)")
    if "x-rate" in attrs:
        try:
            r = float(attrs["x-rate"])
            if not 2 <= r <= 40:
                raise ValueError
            out["rate"] = r
        except ValueError:
            bad("x-rate", "must be a speech rate in phones per second, 2 to 40 (normal Italian: 14.1)")
    for key in ("tension", "articulation"):
        if key in attrs and attrs[key] in (EXPRESSIVITY[key] or ()):
            out[key] = attrs[key]
    return out

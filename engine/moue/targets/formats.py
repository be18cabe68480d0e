"""The output formats by name and file ending, and how an output's format is chosen (--format or the
extension). Light on purpose: a command that writes a .fap file reads these without the avatar writers."""

from __future__ import annotations

from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean

# avatar format -> the file endings it writes (moue.targets.writers.FORMATS adds the writer)
FORMAT_EXTENSIONS = {
    "livelink": (".csv",),
    "arkit": (".json",),
    "talkinghead": (".json",),
    "oculus": (".json",),
    "rhubarb": (".json", ".tsv", ".xml"),
    "moho": (".dat",),
    "polly": (".json", ".jsonl", ".marks"),
}

# output extension -> format, where the extension says it alone
BY_EXTENSION = {".fap": "fap", ".json": "json", ".csv": "csv", ".tsv": "rhubarb", ".xml": "rhubarb",
                ".dat": "moho", ".jsonl": "polly", ".marks": "polly"}
TIMELINE = {"fap": (".fap",), "json": (".json",), "csv": (".csv",)}
ALL_FORMATS = (*TIMELINE, *FORMAT_EXTENSIONS)


# format -> the file name ending of an output named by moue (a batch item, or a command run without -o):
# one for each format, so that several formats of one input never share a file
EXTENSION = {"fap": ".fap", "json": ".json", "csv": ".csv", "livelink": ".livelink.csv", "arkit": ".arkit.json",
             "talkinghead": ".talkinghead.json", "oculus": ".oculus.json", "rhubarb": ".rhubarb.json",
             "moho": ".dat", "polly": ".marks"}

CONVERT_EXTENSION = {".csv": "livelink", ".tsv": "rhubarb", ".xml": "rhubarb", ".dat": "moho", ".jsonl": "polly",
                     ".marks": "polly"}


def pick_format(fmt: Optional[str], out, by_extension: dict = BY_EXTENSION) -> str:
    """The format of an output: --format (checked against the extension), else the extension's."""
    suffix = "" if out is None or str(out) == "-" else out.suffix.lower()
    if fmt is not None:
        if fmt not in ALL_FORMATS:
            raise MoueError(Problem("--format", NOWHERE, 0, "IN010", f"unknown format '{fmt}'; the formats are "
                                    f"{', '.join(ALL_FORMATS)}" + did_you_mean(fmt, ALL_FORMATS)), exit_code=2)
        allowed = TIMELINE.get(fmt) or FORMAT_EXTENSIONS[fmt]
        known = set(BY_EXTENSION) | {e for exts in FORMAT_EXTENSIONS.values() for e in exts}
        if suffix in known and suffix not in allowed:
            raise MoueError(Problem(str(out), NOWHERE, 0, "IN010", f"the extension '{suffix}' contradicts --format {fmt} "
                                    f"(which writes {', '.join(allowed)})"), exit_code=2)
        return fmt
    if out is not None and str(out) == "-" and "fap" in ALL_FORMATS and by_extension is BY_EXTENSION:
        return "fap"                          # stdout without --format: the MPEG-4 FAP stream (issue 34)
    found = by_extension.get(suffix)
    if found is None:
        raise MoueError(Problem(str(out), NOWHERE, 0, "IN010", f"cannot tell the format from '{suffix}'; use one of "
                                f"{', '.join(sorted(by_extension))} or --format ({', '.join(ALL_FORMATS)})"),
                        exit_code=2)
    return found

"""JSON Schemas generated from the models (lesson L15): one per KB file kind, in schemas/.

The schemas are what editors use (yaml-language-server, via `# yaml-language-server: $schema=` lines
and .vscode/settings.json); a test validates every shipped KB file against them with `jsonschema`,
so the editor's view and moue's view agree. `moue schemas --check` fails when they are stale.
"""

from __future__ import annotations

import json
from pathlib import Path

from moue import __version__
from moue.io.atomic import write_output

SCHEMA_VERSION = "1"


def _models() -> dict:
    """KB file kinds, plus the output timeline (schemas/timeline.schema.json)."""
    from moue.io.timeline import Timeline
    from moue.kb.load import KINDS
    return {**KINDS, "timeline": Timeline}


def schema_of(kind: str) -> dict:
    schema = _models()[kind].model_json_schema(by_alias=True)
    return {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "$id": f"https://moue.invalid/schemas/v{SCHEMA_VERSION}/{kind}.schema.json",
            "x-moue-version": __version__.split(".")[0] + "." + __version__.split(".")[1], **schema}


def rendered() -> dict[str, str]:
    from moue.apml.vocabulary import dtd
    out = {f"{k}.schema.json": json.dumps(schema_of(k), indent=2, sort_keys=True, ensure_ascii=False) + "\n"
           for k in _models()}
    out["apml.dtd"] = dtd()
    return out


def write_schemas(out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in rendered().items():
        path = out / name
        write_output(path, text)
        paths.append(path)
    return paths


def check_schemas(out: Path) -> list[str]:
    stale = []
    for name, text in rendered().items():
        path = out / name
        if not path.is_file() or path.read_text(encoding="utf-8") != text:
            stale.append(name)
    return stale

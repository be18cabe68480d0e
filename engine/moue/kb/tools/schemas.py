"""JSON Schemas generated from the models (lesson L15): one per KB file kind, in schemas/.

The schemas are what editors use (yaml-language-server, via `# yaml-language-server: $schema=` lines
and .vscode/settings.json); a test validates every shipped KB file against them with `jsonschema`,
so the editor's view and moue's view agree. `moue schemas --check` fails when they are stale.
"""

from __future__ import annotations

import ast
import inspect
import json
import textwrap
from pathlib import Path

from moue import __version__
from moue.errors import NOWHERE, MoueError, Problem
from moue.io.atomic import write_all

SCHEMA_VERSION = "1"


def _models() -> dict:
    """KB file kinds, plus the output timeline (schemas/timeline.schema.json)."""
    from moue.io.timeline_model import Timeline
    from moue.kb.load import KINDS
    return {**KINDS, "timeline": Timeline}


def attribute_docs(cls) -> dict[str, str]:
    """field -> the docstring written under it in the class body (and its bases'), cleaned like
    pydantic's use_attribute_docstrings. Read here, when schemas are written, so that creating the
    model classes at every start does not parse their source."""
    from pydantic import BaseModel
    out: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if not (isinstance(klass, type) and issubclass(klass, BaseModel)) or klass is BaseModel:
            continue
        try:
            tree = ast.parse(textwrap.dedent(inspect.getsource(klass)))
        except (OSError, TypeError):
            continue
        body = tree.body[0].body
        for a, b in zip(body, body[1:]):
            if (isinstance(a, ast.AnnAssign) and isinstance(a.target, ast.Name) and isinstance(b, ast.Expr)
                    and isinstance(b.value, ast.Constant) and isinstance(b.value.value, str)):
                out[a.target.id] = inspect.cleandoc(b.value.value)
    return out


def _model_classes(root) -> dict[str, type]:
    """Every model class reachable from ``root`` through its fields, by name."""
    import typing

    from pydantic import BaseModel
    seen: dict[str, type] = {}

    def visit(tp):
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            if tp.__name__ in seen:
                return
            seen[tp.__name__] = tp
            for f in tp.model_fields.values():
                visit(f.annotation)
        for arg in typing.get_args(tp):
            visit(arg)
    visit(root)
    return seen


def _describe(schema: dict, cls) -> None:
    props = schema.get("properties", {})
    for name, doc in attribute_docs(cls).items():
        field = cls.model_fields.get(name)
        if field is None:
            continue
        key = field.alias or name
        if key in props and "description" not in props[key]:
            props[key]["description"] = doc


def schema_of(kind: str) -> dict:
    root = _models()[kind]
    schema = root.model_json_schema(by_alias=True)
    classes = _model_classes(root)
    _describe(schema, root)
    for d in schema.get("$defs", {}).values():
        if d.get("title") in classes:
            _describe(d, classes[d["title"]])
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
    """Write every schema into ``out`` (created if missing): all of them or none."""
    if out.exists() and not out.is_dir():
        raise MoueError(Problem(str(out), NOWHERE, 0, "IN001", "cannot write the schemas: exists and is not a folder"),
                        exit_code=2)
    return write_all({out / name: text for name, text in rendered().items()})


def check_schemas(out: Path) -> list[str]:
    stale = []
    for name, text in rendered().items():
        path = out / name
        if not path.is_file() or path.read_text(encoding="utf-8") != text:
            stale.append(name)
    return stale

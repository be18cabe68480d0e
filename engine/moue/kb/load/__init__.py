"""Reading a knowledge base: strict YAML with source positions (yamlload), located schema errors
(schema_errors), the language folders and the parse stage (kbase), validation into the models
(full: ``load_kb``, ``load_manifest_only``), the runtime snapshot that spares the models (snapshot),
and which KB a command uses (workspace).

The names of ``full`` are reached from here (``from moue.kb.load import load_kb``) but imported only
when asked: the snapshot path must not import pydantic (tests/test_snapshot.py)."""


def __getattr__(name: str):
    import importlib
    if name.startswith("__"):
        raise AttributeError(name)
    full = importlib.import_module("moue.kb.load.full")
    try:
        return getattr(full, name)
    except AttributeError:
        raise AttributeError(f"module 'moue.kb.load' has no attribute '{name}'") from None

"""The knowledge base: what the engine knows, as YAML a linguist edits. Four rooms:

- ``model``: the data models (pydantic), one module per kind of file, and the phone-symbol rules
  and vocabularies they share;
- ``load``: reading a KB (strict YAML with source positions, located schema errors, the parse cache
  and snapshot, which KB a command uses); ``moue.kb.load.load_kb`` is the entry point;
- ``check``: the cross-reference checks of `moue validate` (names, phonemes, classes, tables);
- ``tools``: the commands that write KB files (kb new, importers, map-visemes, derive-emotions,
  schemas) and the golden cases of `moue test`.
"""

"""The commands that write KB files: scaffold a language, import Greta's data and lexicons, map and
derive viseme tables, the JSON Schemas, and the golden cases of `moue test`."""

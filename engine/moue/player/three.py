"""three.js for the offline page of `moue view --3d` (issue 35): the vendored ES modules of npm three 0.187.0
(engine/moue/player/vendor/three, MIT) joined into one classic script that defines ``THREE``, so the
page needs no module loader, no network and no CSP source but its scripts' hashes."""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources

_EXPORT = re.compile(r"^export \{([^}]*)\};?\s*$", re.M)
_IMPORT = re.compile(r"^import \{([^}]*)\} from '\./three\.core\.js';\s*$", re.M)
_REEXPORT = re.compile(r"^export \{[^}]*\} from '\./three\.core\.js';\s*$", re.M)


def _names(spec: str) -> list[tuple[str, str]]:
    """`a, b as c` -> [(a, a), (b, c)]: the names before and after `as`."""
    out = []
    for part in spec.split(","):
        part = part.strip()
        if part:
            local, _, public = part.partition(" as ")
            out.append((local.strip(), (public or local).strip()))
    return out


def _read(name: str) -> str:
    return resources.files("moue.player").joinpath("vendor", "three", name).read_text(encoding="utf-8")


@lru_cache(maxsize=1)
def bundle() -> str:
    """The script text: ``const THREE = ...`` with every export of three.core.js and three.module.js."""
    core, module = _read("three.core.js"), _read("three.module.js")
    (core_exports,) = _EXPORT.findall(core)
    core_body = _EXPORT.sub("", core)
    (imports,) = _IMPORT.findall(module)
    module_body = _REEXPORT.sub("", _IMPORT.sub("", module))
    (module_exports,) = _EXPORT.findall(module_body)
    module_body = _EXPORT.sub("", module_body)
    if "import " in "\n".join(line for line in (core_body + module_body).splitlines() if line.startswith("import ")):
        raise ValueError("three.js: an import statement left after joining the modules")
    core_obj = ", ".join(f"{public}: {local}" for local, public in _names(core_exports))
    # `import { a as b }`: the core's export a, named b here
    wanted = ", ".join(f"{a}: {b}" if a != b else a for a, b in _names(imports))
    module_obj = ", ".join(f"{public}: {local}" for local, public in _names(module_exports))
    text = ("const THREE = (() => {\n\"use strict\";\nconst CORE = (() => {\n\"use strict\";\n" + core_body
            + f"\nreturn {{ {core_obj} }};\n}})();\nconst {{ {wanted} }} = CORE;\n" + module_body
            + f"\nreturn Object.freeze(Object.assign({{}}, CORE, {{ {module_obj} }}));\n}})();\n")
    for bad in ("</script", "@@", "<!--"):
        if bad in text:
            raise ValueError(f"three.js: {bad!r} in the joined script would break the page")
    return text

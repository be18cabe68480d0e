"""Issue 32's report of the layering: which module imports which, the import cycles left, and where a
warm `moue animate` spends its imports.

    python bench/imports.py [--importtime]

Reads every module of engine/moue with `ast` (nothing is imported):
- the import-time graph: the `import` statements a module runs when it is imported (module level,
  outside `if TYPE_CHECKING:`); its strongly connected components are the import cycles;
- the use graph: those plus the imports inside functions (a module that reaches another only when a
  function runs), folded to the layers below, printed as the layer diagram: each layer and the layers
  it uses, and any use that goes up a layer (there should be none).
``--importtime``: `python -X importtime -m moue animate --text ciao` in a new process, the modules of
moue, numpy and the rest by their own import time (median of 3 runs).
"""

from __future__ import annotations

import ast
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "engine" / "moue"

#: the layers, top first: a module belongs to the first whose prefix it has
LAYERS = [
    ("cli", ("moue.cli", "moue.commands", "moue.__main__")),
    ("application", ("moue.app", "moue.api", "moue.batch", "moue.extras")),
    ("outputs", ("moue.player", "moue.avatar", "moue.targets", "moue.io")),
    ("pipeline", ("moue.pipeline",)),
    ("kb tools", ("moue.kb.tools",)),
    ("face, lips, speech, apml", ("moue.face", "moue.lips", "moue.speech", "moue.apml")),
    ("kb load, checks, derivations", ("moue.kb.load", "moue.kb.check", "moue.kb", "moue.kb.tools.derive",
                                      "moue.kb.tools.mapvisemes", "moue.kb.tools.tablewriter")),
    ("kb models", ("moue.kb.model",)),
    ("base", ("moue.errors", "moue.faps", "moue.faptable", "moue.utterance", "moue.memo", "moue.cachedir",
              "moue.limits", "moue.lifetime", "moue.heap", "moue.gcpause", "moue.io.atomic")),
]
ROOT = "moue"      # the package itself: its __version__ (read by every layer) and the API's facade functions


def module_name(path: Path) -> str:
    rel = path.relative_to(PKG.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def layer_of(mod: str) -> int:
    if mod == ROOT:
        return 1
    best = None
    for k, (_, prefixes) in enumerate(LAYERS):
        for p in prefixes:
            if mod == p or mod.startswith(p + "."):
                if best is None or len(p) > best[1]:
                    best = (k, len(p))
    return best[0] if best else len(LAYERS) - 1


def _resolve(mod: str, is_pkg: bool, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    base = mod.split(".") if is_pkg else mod.split(".")[:-1]
    base = base[:len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def imports(path: Path, modules: set[str]) -> tuple[set[str], set[str]]:
    """(moue modules imported when this one is imported, moue modules imported inside its functions)."""
    mod = module_name(path)
    tree = ast.parse(path.read_text(encoding="utf-8"))
    at_import, later = set(), set()

    def targets(node) -> set[str]:
        out = set()
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:              # `from P import x`: the module P.x, else (a name defined in P) P itself
            src = _resolve(mod, path.name == "__init__.py", node)
            names = [f"{src}.{a.name}" if f"{src}.{a.name}" in modules else src for a in node.names]
        for n in names:
            while n and n not in modules:          # `from moue.kb.load import snapshot` -> the module
                n = n.rpartition(".")[0]
            if n and n.startswith("moue"):
                out.add(n)
        return out - {mod}

    def walk(body, top: bool):
        for node in body:
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                (at_import if top else later).update(targets(node))
            elif isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
                continue
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
                walk(list(ast.iter_child_nodes(node)), False)
            elif isinstance(node, ast.ClassDef):
                walk(node.body, top)
            else:
                walk(list(ast.iter_child_nodes(node)), top)
    walk(tree.body, True)
    return at_import, later - at_import


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph.get(w, ())))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
    return out


def graphs() -> tuple[dict, dict]:
    files = sorted(p for p in PKG.rglob("*.py") if "vendor" not in p.parts)
    modules = {module_name(p) for p in files}
    at_import, later = {}, {}
    for p in files:
        a, b = imports(p, modules)
        at_import[module_name(p)], later[module_name(p)] = a, b
    return at_import, later


def importtime() -> None:
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(3):
            p = subprocess.run([sys.executable, "-X", "importtime", "-m", "moue", "animate", "--text", "ciao", "-o",
                                str(Path(tmp) / "c.fap"), "-q"], capture_output=True, text=True, cwd=tmp)
            own: dict[str, int] = {}
            for line in p.stderr.splitlines():
                if line.startswith("import time:") and "|" in line and "self" not in line:
                    us, _, name = (x.strip() for x in line[len("import time:"):].split("|"))
                    own[name] = int(us)
            runs.append(own)
    groups = {"moue": [], "numpy": [], "other (stdlib, site)": []}
    for own in runs:
        sums = dict.fromkeys(groups, 0)
        for name, us in own.items():
            key = "moue" if name.split(".")[0] == "moue" else "numpy" if name.split(".")[0] == "numpy" \
                else "other (stdlib, site)"
            sums[key] += us
        for k, v in sums.items():
            groups[k].append(v)
    print("\n`python -X importtime -m moue animate --text ciao`, own import time, median of 3:")
    for k, v in groups.items():
        print(f"  {k:22s} {statistics.median(v) / 1000:6.1f} ms")
    mods = {n: statistics.median(r.get(n, 0) for r in runs) for n in runs[0] if n.split(".")[0] == "moue"}
    top = sorted(mods.items(), key=lambda x: -x[1])[:8]
    print(f"  {len(mods)} moue modules; the slowest: " + ", ".join(f"{n} {us / 1000:.1f}" for n, us in top))


def main() -> None:
    at_import, later = graphs()
    found = cycles(at_import)
    print(f"{len(at_import)} modules; {sum(map(len, at_import.values()))} imports at import time, "
          f"{sum(map(len, later.values()))} more inside functions")
    print(f"import cycles at import time: {len(found)}")
    for c in found:
        print("  " + " <-> ".join(c))
    uses_all = cycles({m: (at_import[m] | later[m]) - {ROOT} for m in at_import if m != ROOT})
    print(f"cycles of use (function-level imports included; `{ROOT}` itself, read for its version, left out): "
          f"{len(uses_all)}")
    for c in uses_all:
        print(f"  {len(c)} modules: " + ", ".join(c))
    print("\nlayers, top first: each uses the layers listed after its name")
    up = []
    for k, (name, _) in enumerate(LAYERS):
        mods = [m for m in at_import if layer_of(m) == k]
        below = sorted({layer_of(t) for m in mods for t in at_import[m] | later[m] if t != ROOT} - {k})
        print(f"  {k}. {name:26s} ({len(mods):3d} modules) -> " + ", ".join(str(b) for b in below if b > k))
        up += [(m, t) for m in mods for t in sorted(at_import[m] | later[m]) if layer_of(t) < k and t != ROOT]
    print(f"uses that go up a layer (`{ROOT}` itself, read for its version, not counted): {len(up)}")
    for m, t in up:
        print(f"  {m} -> {t}")
    if "--importtime" in sys.argv:
        importtime()


if __name__ == "__main__":
    main()

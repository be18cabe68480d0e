"""Issue 32 item 6: every source the KB and the code cite can be followed inside the project: a primary
reference, a file of the KB, or a section of a document under docs/ (W108 checks the KB's)."""

from __future__ import annotations

import re

from conftest import ROOT

from moue.kb.check.sources import PROJECT_FILE, anchors


def test_a_source_naming_a_missing_document_or_section_is_a_located_warning(run, kb_copy):
    path = kb_copy / "rules" / "it" / "correlation.yaml"
    text = path.read_text()
    old = 'source: "paper §8; docs/sources.md#sampling-constraints"'
    assert old in text
    line = text[:text.index(old)].count("\n") + 1
    col = text.splitlines()[line - 1].index('"paper') + 1
    path.write_text(text.replace(old, 'source: "paper §8; phonetics.md §11; docs/sources.md#no-such-part; rules/nope.yaml"'))
    r = run("validate", kb_copy)
    where = f"{path}:{line}:{col}"
    assert [x for x in r.out.splitlines() if "W108" in x] == [
        f"{where}: W108 source: cites docs/sources.md#no-such-part, but docs/sources.md has no section 'no-such-part'",
        f"{where}: W108 source: cites phonetics.md, which names no document of the project: cite a primary "
        "source or docs/NAME.md#SECTION",
        f"{where}: W108 source: cites rules/nope.yaml, which is not a file of this knowledge base"]
    assert r.code == 0


def test_the_shipped_kb_cites_only_what_exists(run):
    r = run("validate")
    assert "W108" not in r.out and r.code == 0


def test_the_code_and_the_docs_cite_only_documents_of_the_project():
    """No module, KB file, document or benchmark names a reference outside the repository, and every
    docs/NAME.md#SECTION they cite exists."""
    outside = re.compile(r"(?<![\w/])(?:phonetics|formats)\.md|style lessons? L\d|\.\./shared|STYLE\.md|DESIGN\.md")
    bad, cited = [], 0
    for folder in ("engine", "rules", "expressions", "visemes", "schemas", "docs", "bench", "tests"):
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix not in (".py", ".yaml", ".md", ".json") or "__pycache__" in path.parts or path.name == "test_sources.py":
                continue
            text = path.read_text(encoding="utf-8")
            bad += [f"{path.relative_to(ROOT)}: {m.group(0)}" for m in outside.finditer(text)]
            for m in PROJECT_FILE.finditer(text):
                name, anchor = m.group(1), m.group(2)
                if name.startswith("docs/") and anchor is not None and not anchor.isupper():   # (not a placeholder)
                    cited += 1
                    if not (ROOT / name).is_file() or anchor not in anchors(ROOT / name):
                        bad.append(f"{path.relative_to(ROOT)}: {name}#{anchor}")
    assert bad == [] and cited > 150

"""Regenerate the `expected:` text of tests/invalid/*.yaml after an intended change of error text or of
the shipped KB's line numbers. Review the diff: error text is an API.

    python tests/regen_invalid.py
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    for fx in sorted((ROOT / "tests" / "invalid").glob("*.yaml")):
        spec = yaml.safe_load(fx.read_text(encoding="utf-8"))
        d = Path(tempfile.mkdtemp()) / "kb"
        for s in ("rules", "expressions", "visemes"):
            shutil.copytree(ROOT / s, d / s)
        f = d / spec["file"]
        text = f.read_text(encoding="utf-8")
        if spec["old"] not in text:
            sys.exit(f"{fx.name}: 'old' no longer occurs in {spec['file']}; edit the fixture")
        f.write_text(text.replace(spec["old"], spec["new"], 1), encoding="utf-8")
        p = subprocess.run([sys.executable, "-m", "moue", "validate", str(d)], capture_output=True, text=True)
        out = p.stdout.replace(f"{d}/", "")
        lines = [f"file: {spec['file']}",
                 "old: " + yaml.safe_dump(spec["old"], width=10000, default_style='"').strip(),
                 "new: " + yaml.safe_dump(spec["new"], width=10000, default_style='"').strip(),
                 f"exit: {p.returncode}", "expected: |"] + ["  " + line for line in out.splitlines()]
        fx.write_text("\n".join(lines) + "\n", encoding="utf-8")
        shutil.rmtree(d.parent)


if __name__ == "__main__":
    main()

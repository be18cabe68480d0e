"""Shared fixtures: the shipped KB (loaded once), a writable copy of it, and a CLI runner."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import Phase, settings

# Property tests run a short version by default; `MOUE_SOAK=1 python -m pytest -k "properties or fuzz"`
# runs the long soak (see README).
# (no explain phase: writing a failing example's patch once took hypothesis past 24 GB, killing the run)
_PHASES = [Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink]
settings.register_profile("default", max_examples=60, deadline=None, phases=_PHASES)
settings.register_profile("soak", max_examples=5000, deadline=None, phases=_PHASES)
settings.load_profile("soak" if os.environ.get("MOUE_SOAK") else "default")

from moue.cli import main
from moue.kb.load import default_kb_dir, load_kb

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="module")
def browser():
    """A real headless Chromium (tests/browser.py), one per test module."""
    if not shutil.which("chromium"):
        pytest.skip("needs Debian's chromium (.ci/run installs it)")
    from browser import Browser
    b = Browser(1200, 1300)
    yield b
    b.close()


@pytest.fixture(scope="session")
def kb():
    return load_kb()


@pytest.fixture
def kb_copy(tmp_path):
    """A copy of the shipped KB in a temporary folder (rules/, expressions/, visemes/, schemas/)."""
    src = default_kb_dir()
    dst = tmp_path / "kb"
    for d in ("rules", "expressions", "visemes", "schemas"):
        shutil.copytree(src / d, dst / d)
    return dst


class Result:
    def __init__(self, code, out, err):
        self.code, self.out, self.err = code, out, err


@pytest.fixture
def run(capsys):
    """Run the moue CLI in-process: run('validate', ...) -> Result(code, stdout, stderr)."""
    def _run(*args):
        code = main([str(a) for a in args])
        captured = capsys.readouterr()
        return Result(code, captured.out, captured.err)
    return _run


def run_subprocess(*args, cwd=None, timeout=120):
    proc = subprocess.run([sys.executable, "-m", "moue", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=timeout)
    return Result(proc.returncode, proc.stdout, proc.stderr)

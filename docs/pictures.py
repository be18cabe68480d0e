"""Makes the README's pictures from the shipped KB: the rendered clip of the paper's §5 example and the
lip-opening plots of Fig. 8 and 9. Run it after a change that moves the face, then commit the files;
tests/test_composition.py fails while docs/anger.gif differs from what `moue render` draws now.

    python docs/pictures.py
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = [
    ["render", "examples/anger.apml", "-o", "docs/anger.gif", "--width", "220"],
    ["plot", "examples/aba.tsv", "--emotions", "neutral,joy", "-o", "docs/fig8_aba_joy.png", "--title",
     "/'aba/: lip opening, neutral vs joy (cf. paper Fig. 8)"],
    ["plot", "examples/mamma.tsv", "--emotions", "neutral,disgust", "-o", "docs/fig9_mamma_disgust.png", "--title",
     "/mamma/: lip opening, neutral vs disgust (cf. paper Fig. 9)"],
]


def main() -> int:
    for args in COMMANDS:
        code = subprocess.run([sys.executable, "-m", "moue", *args, "--kb", "shipped"], cwd=ROOT).returncode
        if code:
            return code
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

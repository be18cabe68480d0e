"""`moue test [KB_DIR]`: a knowledge base's own golden cases, in each language folder's tests/*.tsv.

    word<TAB>phones              the built-in model reads the word as these phones (stress marks included)
    phrase<TAB>closed at p b m   each listed phoneme of the phrase closes the lips (ULH + LLH <= 0)

A language without a built-in model (files.speech) whose manifest names an espeak-ng voice is spoken by
espeak-ng instead (its phones, after the language's symbol map; its timing for the lips).

'#' starts a comment line. Every mismatch is reported as `file:line: expected ... got ...`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem


def cases(kb) -> list[tuple[str, Path, str]]:
    """(language, file, display path) of every case file."""
    out = []
    for lang in sorted(kb.languages):
        folder = kb.root / "rules" / lang / "tests"
        for f in sorted(folder.glob("*.tsv")) if folder.is_dir() else []:
            out.append((lang, f, f"rules/{lang}/tests/{f.name}"))
    return out


def speak(lk, text: str, shown: str):
    from moue.speech.builtin import text_to_utterance
    if lk.speech is None and lk.manifest.espeak is not None:
        from moue.speech.espeak import espeak_utterance
        return espeak_utterance(lk, text, shown)
    return text_to_utterance(lk, text, shown)


def run_cases(kb) -> tuple[int, int, list[str]]:
    """(cases, failed cases, the mismatch lines)."""
    from moue.lips.run import run_lips
    from moue.speech.builtin import g2p_for
    n, failed, bad = 0, 0, []
    for lang, path, shown in cases(kb):
        lk = kb.language(lang)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise MoueError(Problem(shown, NOWHERE, 0, "IN001", f"cannot read file: {exc}")) from None
        for k, line in enumerate(text.splitlines(), 1):
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) != 2 or not fields[0].strip() or not fields[1].strip():
                raise MoueError(Problem(shown, k, 1, "IN002", "expected TEXT<TAB>PHONES or TEXT<TAB>closed at "
                                        f"SYMBOLS, got {len(fields)} field(s)"))
            what, expected = fields[0].strip(), fields[1].strip()
            n += 1
            before = len(bad)
            if expected.startswith("closed at "):
                want = set(expected[len("closed at "):].split())
                utt = speak(lk, what, shown)
                # the continuous lip curves (sampled every 2 ms), not the 25-fps frames: espeak-ng's 30 ms
                # closures fall between two frames (issue 33: "a lip opening of nan mm")
                st = run_lips(kb, utt, fps=500.0)
                opening = st.curves[:, 0] + st.curves[:, 1]
                for p in utt.phones:
                    if p.base in want:
                        inside = (st.frames >= p.start) & (st.frames < p.end)
                        got = float(opening[inside].min()) if inside.any() else \
                            float(np.interp(0.5 * (p.start + p.end), st.frames, opening))
                        if not got <= 0:
                            bad.append(f"{shown}:{k}: {what}: expected /{p.base}/ at {p.start:.3f} s closed, got "
                                       f"a lip opening of {got:.2f} mm")
            elif lk.speech is None and lk.manifest.espeak is not None:
                got = " ".join(p.symbol for p in speak(lk, what, shown).phones if p.base != "pause")
                if got != expected:
                    bad.append(f"{shown}:{k}: {what}: expected '{expected}' got '{got}'")
            else:
                got = " ".join(g2p_for(lk).word(what.lower()))
                if got != expected:
                    bad.append(f"{shown}:{k}: {what}: expected '{expected}' got '{got}'")
            failed += len(bad) > before
    return n, failed, bad

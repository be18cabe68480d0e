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

from moue.errors import NOWHERE, Problem


def cases(kb, only: str | None = None) -> list[tuple[str, Path, str]]:
    """(language, file, display path) of every case file (of one language when ``only``)."""
    out = []
    for lang in sorted(kb.languages):
        if only is not None and lang != only:
            continue
        folder = kb.root / "rules" / lang / "tests"
        for f in sorted(folder.glob("*.tsv")) if folder.is_dir() else []:
            out.append((lang, f, f"rules/{lang}/tests/{f.name}"))
    return out


def case_lines(lk, path: Path, shown: str) -> tuple[list[tuple[int, str, str]], list[Problem]]:
    """The cases of one file, (line, text, expected), and a located problem for each line that is not
    one (a malformed line, a phone or a closing symbol the language does not have): `moue validate`
    reports them, `moue test` reports them and runs the rest (issue 33 item 13)."""
    from moue.kb.model.symbols import LangSymbols
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        return [], [Problem(shown, NOWHERE, 0, "IN001", f"cannot read file: {exc}")]
    sym = LangSymbols.of(lk.manifest)
    out, problems = [], []
    for k, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        fields = line.split("\t")
        if len(fields) != 2 or not fields[0].strip() or not fields[1].strip():
            hint = " (spaces where a TAB should be?)" if len(fields) == 1 and "  " in line.strip() else ""
            problems.append(Problem(shown, k, 1, "IN002", f"expected TEXT<TAB>PHONES or TEXT<TAB>closed at SYMBOLS, "
                                    f"got {len(fields)} field(s){hint}"))
            continue
        what, expected = fields[0].strip(), fields[1].strip()
        closed = expected.startswith("closed at ")
        symbols = expected[len("closed at "):].split() if closed else expected.split()
        # 'closed at' names phonemes (p b m), a word's phones are phone-set symbols (stress marks included)
        unknown = [x for x in symbols if (x not in lk.manifest.phonemes if closed else sym.parse(x) is None)]
        if unknown:
            col = len(fields[0]) + 2 + fields[1].index(unknown[0])
            problems.append(Problem(shown, k, col, "KB020", f"'{unknown[0]}' is not a "
                                    f"{'phoneme' if closed else 'phone'} of language '{lk.id}'"))
            continue
        out.append((k, what, expected))
    return out, problems


def check_cases(kb) -> list[Problem]:
    """The problems of every golden case file (for `moue validate`)."""
    problems: list[Problem] = []
    for lang, path, shown in cases(kb):
        problems += case_lines(kb.language(lang), path, shown)[1]
    return problems


def speak(lk, text: str, shown: str):
    from moue.speech.builtin import text_to_utterance
    if lk.speech is None and lk.manifest.espeak is not None:
        from moue.speech.espeak import espeak_utterance
        return espeak_utterance(lk, text, shown)
    return text_to_utterance(lk, text, shown)


def open_targets(lk, phonemes: set[str], where: str) -> list[str]:
    """A closure's own targets must close the lips (ULH + LLH apex <= 0 in every context of every viseme
    table of the language): the interpolation pass keeps one closed frame of every `closures` segment
    whatever its targets (rules/pipeline.yaml), so the curves alone pass a /m/ given the lips of /n/
    (issue 33 item 5). One line per phoneme, naming the first open entry."""
    from moue.kb.check.lang import fallbacks_of, resolve
    from moue.kb.model.symbols import LangSymbols
    sym = LangSymbols.of(lk.manifest)
    out = []
    for ph in sorted(phonemes):
        for emo, table in lk.visemes.items():
            got = resolve(table, "consonant", ph, sym, fallbacks_of(lk, table))
            entry = table.consonants.get(got) if got is not None else None
            opened = [(ctx, t.ULH.apex + t.LLH.apex) for ctx, t in (entry or {}).items() if t.ULH.apex + t.LLH.apex > 0]
            if opened:
                ctx, v = max(opened, key=lambda x: x[1])
                via = f" (the entry of '{got}')" if got != ph else ""
                out.append(f"{where}: expected /{ph}/ closed, but its {emo} targets{via} open the lips: ULH + LLH = "
                           f"{v:.2f} mm in context '{ctx}' ({lk.viseme_paths[emo]})")
                break
    return out


def run_cases(kb, only: str | None = None) -> tuple[int, int, list[str]]:
    """(cases, failed cases, the mismatch lines). A malformed line is a failed case with its located
    message; the other cases still run."""
    from moue.lips.run import run_lips
    from moue.speech.builtin import g2p_for
    n, failed, bad = 0, 0, []
    for lang, path, shown in cases(kb, only):
        lk = kb.language(lang)
        lines, problems = case_lines(lk, path, shown)
        n += len(problems)
        failed += len(problems)
        bad += [p.render() for p in problems]
        for k, what, expected in lines:
            n += 1
            before = len(bad)
            if expected.startswith("closed at "):
                want = set(expected[len("closed at "):].split())
                bad += open_targets(lk, want, f"{shown}:{k}: {what}")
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

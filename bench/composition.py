"""Issue 30's numbers of the composed face: over the paper's example and a grid (6 emotions x intensity
0.25/1/1.5/2 x 3 sentences, builtin timing, style default), the frames where an outer lip contour lies
inside the inner one (moue's neutral face: player/geometry.py), and the frames of an affect's apex where a
brow FAP does not have the sign of the affect's own library entry; and /'aba/'s peak lip opening under joy
at several intensities.

    python bench/composition.py
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from moue import faps  # noqa: E402
from moue.apml.parse import parse_apml  # noqa: E402
from moue.apml.timing import apply_doc_pauses  # noqa: E402
from moue.kb.load import load_kb  # noqa: E402
from moue.pipeline import animate  # noqa: E402
from moue.speech.builtin import text_to_utterance  # noqa: E402

UPPER, LOWER, MNS = (8.0, 9.5), (10.5, 9.0), 28.0 / 1024
PAIRS = [("lower_t_midlip", "lower_t_midlip_o", UPPER[0]), ("lower_t_lip_lm", "lower_t_lip_lm_o", UPPER[1]),
         ("lower_t_lip_rm", "lower_t_lip_rm_o", UPPER[1]), ("raise_b_midlip", "raise_b_midlip_o", LOWER[0]),
         ("raise_b_lip_lm", "raise_b_lip_lm_o", LOWER[1]), ("raise_b_lip_rm", "raise_b_lip_rm_o", LOWER[1])]
BROWS = list(range(31, 37))
SENTENCES = ["la mamma mostra il quadro", "ufo, idee, pipa, bambù", "sbrigati! il babbo mangia la mela"]


def run(kb, path):
    doc = parse_apml(path)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, str(path)), doc, lk)
    return animate(kb, utt, doc)


def counts(res) -> tuple[int, int]:
    t = res.table
    cross = np.zeros(t.n_frames, bool)
    for inner, outer, thick in PAIRS:
        cross |= (t.row(faps.resolve(outer).number) - t.row(faps.resolve(inner).number)) * MNS >= thick
    wrong = 0
    for inst in res.instances:
        if inst.emotion is None:
            continue
        env = inst.envelope()
        apex = inst.start + np.flatnonzero(env >= 1 - 1e-12)
        apex = apex[apex < t.n_frames]
        for n in BROWS:
            v = inst.values.get(n)
            if v:
                wrong += int((np.sign(t.row(n)[apex]) != np.sign(v)).sum())
    return int(cross.sum()), wrong


def main() -> None:
    kb = load_kb()
    with tempfile.TemporaryDirectory() as tmp:
        cross, wrong = counts(run(kb, ROOT / "examples" / "anger.apml"))
        print(f"examples/anger.apml: {cross} crossing frames, {wrong} affect-apex brow values of the wrong sign")
        total_c = total_w = cases = 0
        for emotion in ("anger", "joy", "sadness", "disgust", "fear", "surprise"):
            for intensity in (0.25, 1.0, 1.5, 2.0):
                for k, text in enumerate(SENTENCES):
                    p = Path(tmp) / f"{emotion}{intensity}{k}.apml"
                    p.write_text(f'<apml><theme belief-relation="gen-spec" affect="{emotion}" '
                                 f'intensity="{intensity}">{text} <pause sec="0.6"/> {text}</theme></apml>')
                    c, w = counts(run(kb, p))
                    total_c, total_w, cases = total_c + c, total_w + w, cases + 1
        print(f"grid ({cases} documents, each affect with a gen-spec belief relation): {total_c} crossing frames, "
              f"{total_w} affect-apex brow values of the wrong sign")
    from moue.kb.model.names import PARAMS
    from moue.lips.emotion_course import course
    from moue.lips.run import run_lips
    from moue.speech.timing import read_timing
    utt = read_timing(kb, ROOT / "examples" / "aba.tsv", "it")
    u, lo = PARAMS.index("ULH"), PARAMS.index("LLH")
    peaks = []
    for x in (0.5, 1.0, 1.5, 2.0, 5.0, 10.0):
        st = run_lips(kb, utt, course=course(kb, utt, None, "joy", x, 25.0))
        peaks.append(f"{x:g}: {float((st.curves[:, u] + st.curves[:, lo]).max()):.2f} mm")
    print("/'aba/ (examples/aba.tsv) peak lip opening under joy at intensity " + ", ".join(peaks))


if __name__ == "__main__":
    main()

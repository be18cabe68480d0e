"""The behaviours of an agent style measured against the numbers it declares (issue 19).

    python bench/behaviour.py [--minutes 5] [--seeds 5]

On a document of about 5 minutes of Italian (built-in timing, the mix of tags of bench/animate.py with
turn allocation), per style and seed: blinks per minute (against the declared range), blink phases
(closing, closed, opening: against the declared ranges; at 100 fps), the share of time the gaze is
away (against the declared aversion ratio), the mean length of a look at the listener (against the
declared mutual gaze), nods per accent, the peak idle head angles (against the declared amplitudes),
the gaze shifts' eye speed, which looks the head joins and its speed and lag (against gaze.eye_speed and
gaze.head), turns aside per accent, the head's pitch at low and high boundary tones, sadness's head and
gaze, and the cost of the behaviour pass.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from animate import document  # noqa: E402

from moue.apml.parse import parse_apml  # noqa: E402
from moue.apml.timing import apply_doc_pauses  # noqa: E402
from moue.kb.load import load_kb  # noqa: E402
from moue.pipeline import animate  # noqa: E402
from moue.speech.builtin import text_to_utterance  # noqa: E402


def runs(values) -> list[tuple[int, int]]:
    """(start, length) of the runs of True."""
    v = np.concatenate([[False], values, [False]]).astype(np.int8)
    d = np.diff(v)
    a, b = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    return list(zip(a.tolist(), (b - a).tolist()))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--minutes", type=float, default=5.0)
    ap.add_argument("--seeds", type=int, default=5)
    a = ap.parse_args()
    kb = load_kb()
    src = document(a.minutes).replace("<apml>", '<apml><turnallocation type="take">', 1)
    src = src.replace("</apml>", "</turnallocation></apml>")
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".apml", delete=False) as fh:
        fh.write(src)
    doc = parse_apml(fh.name)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, fh.name), doc, lk)
    print(f"document: {utt.duration / 60:.1f} min of speech, {sum(t.name == 'emphasis' for t in doc.tags)} accents")
    for name in sorted(kb.styles):
        st = kb.models[kb.styles[name]]
        b, g, h = st.blink, st.gaze, st.head
        rate, phases, away, at_len, nods, peaks, cost, aside = [], [], [], [], [], [], [], []
        coord = None
        for seed in range(a.seeds):
            t = time.perf_counter()
            res = animate(kb, utt, doc, fps=25.0, style=name, seed=seed)
            whole = time.perf_counter() - t
            t = time.perf_counter()
            animate(kb, utt, doc, fps=25.0, style="none", seed=seed)
            cost.append(whole - (time.perf_counter() - t))
            inst = res.behaviour.instances
            bl = [i for i in inst if i.meaning == b.expression]
            rate.append(len(bl) / utt.duration * 60)
            eyes = (np.abs(res.table.row(23)) + np.abs(res.table.row(25))) > 0
            away.append(eyes.mean())
            at_len.append(np.mean([n for _, n in runs(~eyes)]) / 25)
            nods.append(sum(i.tag.startswith("head.nod") for i in inst) / max(1, sum(t.name == "emphasis"
                                                                                   for t in doc.tags)))
            peaks.append([np.abs(res.behaviour.idle.row(n)).max() for n in (48, 49, 50)])
            aside.append(sum(i.tag.startswith("head.aside") for i in inst) / max(1, sum(t.name == "emphasis"
                                                                                    for t in doc.tags)))
            if seed == 0:
                fine = animate(kb, utt, doc, fps=100.0, style=name, seed=seed)
                fb = [i for i in fine.behaviour.instances if i.meaning == b.expression]
                phases = [(i.onset / 100, i.apex / 100, i.offset / 100) for i in fb]
                coord = gaze_head(kb, st, fine, utt)
        ph = np.array(phases)
        print(f"\nstyle {name}: {st.description}")
        print(f"  blinks/min      {np.mean(rate):6.1f} (seeds {min(rate):.1f}-{max(rate):.1f}); declared "
              f"{b.rate.min:g}-{b.rate.max:g}, periodic mean {b.rate.mean:g}")
        for k, key in enumerate(("closing", "closed", "opening")):
            r = getattr(b, key)
            print(f"  blink {key:8s} {ph[:, k].mean() * 1000:5.0f} ms (range {ph[:, k].min() * 1000:.0f}-"
                  f"{ph[:, k].max() * 1000:.0f}); declared {r.min * 1000:.0f}-{r.max * 1000:.0f} ms")
        print(f"  gaze away share {np.mean(away):6.2f} (seeds {min(away):.2f}-{max(away):.2f}); declared "
              f"aversion ratio {g.aversion_ratio:g}")
        print(f"  look at, mean   {np.mean(at_len):6.2f} s; declared mutual gaze {g.mutual_gaze:g} s")
        print(f"  nods per accent {np.mean(nods):6.2f}; declared chance {h.nod.on.get('accent', 0):g}")
        pk = np.array(peaks).max(axis=0)
        print(f"  idle peak (AU)  pitch {pk[0]:.0f} yaw {pk[1]:.0f} roll {pk[2]:.0f}; declared "
              f"{h.idle.amplitude.get('head_pitch', 0):g} {h.idle.amplitude.get('head_yaw', 0):g} "
              f"{h.idle.amplitude.get('head_roll', 0):g}")
        if coord is not None:
            c = coord
            print(f"  eye speed       {c['eye_speed']:6.0f} deg/s (mean over {c['looks']} looks at 100 fps); declared "
                  + (f"{g.eye_speed:g} deg/s" if g.eye_speed else f"shift {g.shift:g} s"))
            if g.head is not None:
                print(f"  head joins      {c['joined']} of {c['looks']} looks, the narrowest {c['narrowest']:.1f} deg, "
                      f"the widest eyes-only {c['widest_alone']:.1f} deg; declared beyond {g.head.beyond:g} deg")
                if c["joined"]:
                    print(f"  head speed      {c['head_speed']:6.0f} deg/s, lag {c['lag'] * 1000:.0f} ms after the eyes; "
                          f"declared {g.head.speed:g} deg/s, {g.head.lag * 1000:.0f} ms")
        for mv_name, mv in (h.moves or {}).items():
            if mv_name == "aside":
                print(f"  turns aside per accent {np.mean(aside):5.2f}; declared chance {mv.on.get('accent', 0):g}")
        tones = tone_heads(kb, name)
        if tones:
            print(f"  boundary tones  head pitch at the tone's movement: LL {tones['low']:+.1f} deg, HH "
                  f"{tones['high']:+.1f} deg (+ = down)")
        print(f"  behaviour pass  {np.median(cost) * 1000:6.1f} ms for {utt.duration / 60:.1f} min "
              f"({len(inst)} instances)")
    sad = sadness_head(kb)
    print(f"\nsadness (library): head pitch {sad[0]:+.1f} deg, eyes {sad[1]:+.1f} deg at its apex (+ = down)")
    return 0


AU_DEG = 1e-5 * 180 / np.pi


def gaze_head(kb, st, res, utt) -> dict:
    """The looks of a 100-fps run: eye speed (angle / shift time), which looks the head joins, the head's speed
    and lag, read from the head's part of the face (moue.face.behaviour.gaze.coordination)."""
    from moue.face.behaviour.gaze import coordination, turn_degrees
    g, fps = st.gaze, 100.0
    looks = [i for i in res.behaviour.instances if i.tag.startswith("gaze.") and i.values]
    out = {"looks": len(looks), "eye_speed": float(np.mean([turn_degrees(i.values) / (i.onset / fps) for i in looks]))
           if looks else float("nan"), "joined": 0, "narrowest": float("nan"), "widest_alone": float("nan")}
    if g.head is None:
        return out
    speeds, lags, joined, alone = [], [], [], []
    for look in looks:
        angle = turn_degrees(look.values)
        one = coordination(st, [(look, angle)], res.table.n_frames, fps)
        if one is None:
            alone.append(angle)
            continue
        joined.append(angle)
        row = np.hypot(one.row(49), one.row(48))
        mid = look.start + look.onset + look.apex // 2
        moving = np.flatnonzero(row[look.start:mid] > 1e-9)
        full = np.flatnonzero(row[look.start:mid] >= row[mid] - 1e-9)[0]
        lags.append((moving[0] - 1) / fps)
        speeds.append((angle - g.head.beyond) / ((full - moving[0] + 1) / fps))
    out.update(joined=len(joined), narrowest=min(joined) if joined else float("nan"),
               widest_alone=max(alone) if alone else float("nan"))
    if joined:
        out.update(head_speed=float(np.mean(speeds)), lag=float(np.mean(lags)))
    return out


def tone_heads(kb, style: str) -> dict:
    """Mean head pitch at the apex of the tone movements of a few sentences ending in LL and HH."""
    import tempfile
    body = ('<performative type="inform"><theme>la mamma mostra il quadro<boundary type="LL"/></theme> '
            '<rheme>e il nonno arriva<boundary type="HH"/></rheme></performative>\n') * 8
    with tempfile.NamedTemporaryFile("w", suffix=".apml", delete=False) as fh:
        fh.write('<apml xml:lang="it">' + body + "</apml>")
    doc = parse_apml(fh.name)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, fh.name), doc, lk)
    res = animate(kb, utt, doc, fps=25.0, style=style, seed=0)
    pitch = res.table.row(48) * AU_DEG
    got = {"low": [], "high": []}
    for i in res.behaviour.instances:
        for key in got:
            if i.tag.startswith(f"head.tone_{key}."):
                got[key].append(pitch[i.start + i.onset])
    return {k: float(np.mean(v)) for k, v in got.items() if v} if all(got.values()) else {}


def sadness_head(kb) -> tuple[float, float]:
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".apml", delete=False) as fh:
        fh.write('<apml xml:lang="it"><performative type="inform"><rheme affect="sadness">la mamma mostra il quadro '
                 "alla nonna</rheme></performative></apml>")
    doc = parse_apml(fh.name)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, fh.name), doc, lk)
    res = animate(kb, utt, doc, fps=25.0, style="none", seed=0)
    sad = next(i for i in res.instances if i.meaning == "sadness")
    apex = sad.start + sad.onset + sad.apex // 2
    return float(res.table.row(48)[apex] * AU_DEG), float(res.table.row(25)[apex] * AU_DEG)


if __name__ == "__main__":
    raise SystemExit(main())

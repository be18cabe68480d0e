"""`moue plot`: lip-opening curves (ULH + LLH) of one or more runs on one figure, with the phoneme
boundaries as vertical lines, like the paper's Fig. 8 (/'aba/ joy vs neutral) and Fig. 9 (/mamma/
disgust vs neutral). PNG or SVG, rendered headless (matplotlib's Agg backend)."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from moue.kb.model.names import PARAMS

# The paper's figures: neutral blue solid, the emotion red dotted (Fig. 8 joy, Fig. 9 disgust); each emotion
# has its own style, and no two curves of one plot share a style.
PREFERRED = {"neutral": ("tab:blue", "-"), "joy": ("tab:red", ":"), "disgust": ("tab:red", ":"),
             "surprise": ("tab:green", "--"), "fear": ("tab:purple", "-."), "anger": ("tab:orange", "--"),
             "sadness": ("tab:gray", "-.")}
STYLES = [*dict.fromkeys(PREFERRED.values()), ("tab:brown", ":"), ("tab:cyan", "-"), ("tab:olive", ":"),
          ("tab:pink", "--"), ("black", "-.")]


def styles(labels: list[str]) -> list[tuple[str, str]]:
    out: list[tuple[str, str]] = []
    for label in labels:
        want = PREFERRED.get(label)
        if want is None or want in out:
            want = next((s for s in STYLES if s not in out), STYLES[len(out) % len(STYLES)])
        out.append(want)
    return out


def series(st, param: str) -> np.ndarray:
    if param == "opening":
        return st.curves[:, PARAMS.index("ULH")] + st.curves[:, PARAMS.index("LLH")]
    return st.curves[:, PARAMS.index(param)]


def plot_runs(utt, runs: list[tuple[str, object]], param: str, out: Path, title: str | None = None) -> bytes:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4), dpi=100)
    # each later curve thinner and on top, so curves that coincide (joy and anger on /'aba/ outside the
    # bilabial) still show every one: the earlier as a wider band around the later (issue 34 item 7)
    widths = np.linspace(3.2, 1.8, len(runs)) if len(runs) > 1 else [2.0]
    for k, ((label, st), (color, style)) in enumerate(zip(runs, styles([label for label, _ in runs]))):
        ax.plot(st.frames, series(st, param), style, color=color, linewidth=widths[k], label=label, zorder=2 + k,
                alpha=0.9)
    top = ax.get_ylim()[1]
    for p in utt.phones:
        ax.axvline(p.start, color="0.75", linewidth=0.8)
        ax.text(0.5 * (p.start + p.end), top, p.symbol, ha="center", va="bottom", fontsize=9)
    ax.axvline(utt.phones[-1].end, color="0.75", linewidth=0.8)
    ax.axhline(0, color="0.5", linewidth=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("lip opening ULH + LLH (mm; below 0: compression)" if param == "opening" else f"{param} (mm)")
    if title:
        ax.set_title(title, pad=18)
    ax.legend(loc="upper right")
    fig.tight_layout()
    buf = io.BytesIO()
    fmt = "svg" if Path(out).suffix.lower() == ".svg" else "png"
    fig.savefig(buf, format=fmt, metadata={"Date": None} if fmt == "svg" else {"Software": "moue"})
    plt.close(fig)
    return buf.getvalue()

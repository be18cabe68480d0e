"""The avatar's morph targets as FAP poses (issue 35): each ARKit blendshape is the face at the FAP values
for which moue's own ARKit mapping (expressions/targets/arkit.yaml) gives that blendshape 1, and each
Oculus viseme the face at the lip targets of its phonemes (expressions/targets/cues.yaml, the viseme
tables of visemes/). So a FAP value and the blendshape it maps to move the same points
(docs/avatars.md "The 3-D head")."""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.targets.names import ARKIT, OCULUS

# the Oculus visemes as Ready Player Me and TalkingHead name their morph targets (docs/sources.md#avatar-formats)
VISEME_TARGETS = {v: "viseme_" + {"ih": "I", "oh": "O", "ou": "U"}.get(v, v) for v in OCULUS}
TARGETS = tuple(ARKIT) + tuple(VISEME_TARGETS.values())


def _param_faps(kb) -> dict[str, list[tuple[int, float]]]:
    """Lip parameter -> [(FAP number, FAPU per mm)] (expressions/face.yaml lips)."""
    out: dict[str, list] = {}
    for entry in kb.face.lips:
        for ref in entry.faps:
            out.setdefault(entry.param, []).append((faps.resolve(ref).number, float(entry.gain)))
    return out


def _set(v: np.ndarray, kb, source: str, value: float, by_param) -> None:
    """Give ``source`` (a term's `from`) ``value`` in the FAP vector v (FAPU, column i = FAP i + 1)."""
    if source == "opening":
        for p in ("ULH", "LLH"):
            _set(v, kb, p, value / 2, by_param)
    elif source == "protrusion":
        for p in ("UP", "LP"):
            _set(v, kb, p, value, by_param)
    elif source in by_param:
        for num, gain in by_param[source]:
            v[num - 1] += gain * value
    else:
        v[faps.BY_NAME[source].number - 1] += value


# Blendshapes whose pose is not the inverse of their first term (the ARKit meaning needs the lips too)
# or that moue's mapping leaves at 0 (their pose is stated here, in FAPs): name -> [(source, value)].
POSES: dict[str, list[tuple[str, float]]] = {
    "mouthDimpleLeft": [("stretch_l_cornerlip_o", 120.0), ("stretch_l_cornerlip", 120.0), ("raise_l_cornerlip_o", 40.0)],
    "mouthDimpleRight": [("stretch_r_cornerlip_o", 120.0), ("stretch_r_cornerlip", 120.0), ("raise_r_cornerlip_o", 40.0)],
    "mouthShrugUpper": [("lower_t_midlip_o", -80.0), ("lower_t_lip_lm_o", -80.0), ("lower_t_lip_rm_o", -80.0)],
}


def arkit_poses(kb) -> dict[str, np.ndarray]:
    """ARKit blendshape -> its FAP pose (68,)."""
    by_param = _param_faps(kb)
    out = {}
    for name in ARKIT:
        v = np.zeros(68)
        if name in POSES:
            for source, value in POSES[name]:
                _set(v, kb, source, value, by_param)
        else:
            terms = kb.arkit.controls.get(name) or []
            if terms:
                t = terms[0]
                _set(v, kb, t.source, t.offset + 1.0 / t.gain, by_param)
        out[name] = v
    return out


def viseme_poses(kb, lang: str = "it") -> dict[str, np.ndarray]:
    """Oculus viseme -> the FAP pose of the mean lip targets of its phonemes in ``lang`` (each vowel's
    apex over its consonant contexts, each consonant's over its vowel contexts; neutral emotion).
    A viseme without phonemes in ``lang`` (Italian has no TH) takes the targets of the nearest one
    that has: TH the lips of FF's neighbour DD (tongue between the teeth, lips as for /t/)."""
    from moue.lips.compiled import CONSONANT_CODE, VOWEL_CODE, CompiledLanguage
    cl = CompiledLanguage(kb, lang)
    table = cl.table("neutral")
    used, weights = cl.fap_matrix
    classes = kb.cues.languages[lang]
    means: dict[str, np.ndarray] = {}
    for vis in OCULUS:
        rows = []
        for ph in classes.get(vis, []):
            i = cl.index.get(ph)
            if i is None:
                continue
            if cl.type_code[i] == VOWEL_CODE:
                rows.append(np.nanmean(table.vowel[i, 0, :, :, 0], axis=0))
            elif cl.type_code[i] == CONSONANT_CODE:
                rows.append(np.nanmean(table.consonant[i, :, :, 0], axis=0))
        if rows:
            means[vis] = np.mean(rows, axis=0)
    means.setdefault("TH", means.get("DD"))
    out = {}
    for vis in OCULUS:
        v = np.zeros(68)
        m = means.get(vis)
        if vis != "sil" and m is not None:
            fap_values = weights.T @ np.nan_to_num(m)
            for num, x in zip(used, fap_values):
                v[num - 1] = x
        out[VISEME_TARGETS[vis]] = v
    return out


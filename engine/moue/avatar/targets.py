"""The avatar's morph targets as FAP poses (issue 35): each ARKit blendshape is the face at the FAP values
for which moue's own ARKit mapping (expressions/targets/arkit.yaml) gives that blendshape 1, and each
Oculus viseme the face at the lip targets of its phonemes (expressions/targets/cues.yaml, the viseme
tables of visemes/). So a FAP value and the blendshape it maps to move the same points
(docs/avatars.md "The 3-D head")."""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.targets.names import ARKIT, OCULUS, RPM_VISEMES, VISEME_STAND_IN

# the Oculus visemes as Ready Player Me and TalkingHead name their morph targets (docs/sources.md#avatar-formats)
VISEME_TARGETS = dict(zip(OCULUS, RPM_VISEMES))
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


JAW_SHARE = 0.9      # of the jaw's drop the lower lip and teeth ride (moue.player.geometry: the lower incisors)
_LOWER = ("raise_b_midlip", "raise_b_lip_lm", "raise_b_lip_rm", "raise_b_midlip_o", "raise_b_lip_lm_o", "raise_b_lip_rm_o")
_JAW = 11.0 * 25.0   # open_jaw at jawOpen 1: JAW 25 mm (arkit.yaml gain 0.04) x face.yaml's gain 11

# Blendshapes whose pose is not the even inverse of their terms, stated in FAPs (FAPU): name -> [(FAP, value)].
# ARKit's meanings (docs/avatars.md "The 3-D head"): jawOpen takes the lower lip with the jaw (its share);
# mouthClose brings the lower lip back up onto the upper one against an open jaw; mouthLowerDown and
# mouthUpperUp move one side of a lip (the middle point half, so left + right move it whole), and the
# lower lip beyond the jaw's share (arkit.yaml reads it so); the corners' controls move the inner and outer
# corner together, as the lip model's LW and CR do. Poses for the controls moue's mapping leaves at 0
# (dimples, shrugUpper, tongueOut) make the head usable by other ARKit sources.
POSES: dict[str, list[tuple[str, float]]] = {
    "jawOpen": [("open_jaw", _JAW)] + [(f, -JAW_SHARE * _JAW) for f in _LOWER],
    "mouthClose": [(f, JAW_SHARE * _JAW) for f in _LOWER],
    "mouthLowerDownLeft": [("raise_b_lip_lm", -303.0), ("raise_b_midlip", -151.5)],
    "mouthLowerDownRight": [("raise_b_lip_rm", -303.0), ("raise_b_midlip", -151.5)],
    "mouthUpperUpLeft": [("lower_t_lip_lm", -149.0), ("lower_t_lip_lm_o", -149.0), ("lower_t_midlip", -74.5),
                         ("lower_t_midlip_o", -74.5)],
    "mouthUpperUpRight": [("lower_t_lip_rm", -149.0), ("lower_t_lip_rm_o", -149.0), ("lower_t_midlip", -74.5),
                          ("lower_t_midlip_o", -74.5)],
    "mouthStretchLeft": [("stretch_l_cornerlip_o", 100.0), ("stretch_l_cornerlip", 100.0)],
    "mouthStretchRight": [("stretch_r_cornerlip_o", 100.0), ("stretch_r_cornerlip", 100.0)],
    "mouthSmileLeft": [("raise_l_cornerlip_o", 149.0), ("raise_l_cornerlip", 149.0)],
    "mouthSmileRight": [("raise_r_cornerlip_o", 149.0), ("raise_r_cornerlip", 149.0)],
    "mouthFrownLeft": [("raise_l_cornerlip_o", -149.0), ("raise_l_cornerlip", -149.0)],
    "mouthFrownRight": [("raise_r_cornerlip_o", -149.0), ("raise_r_cornerlip", -149.0)],
    # opening -4 mm (arkit.yaml: press 1 at 4 mm of compression) on one side: ULH = LLH = -2 mm there
    "mouthPressLeft": [("lower_t_lip_lm", 16.0), ("lower_t_lip_lm_o", 16.0), ("lower_t_midlip", 8.0),
                       ("lower_t_midlip_o", 8.0), ("raise_b_lip_lm", 76.0), ("raise_b_midlip", 38.0),
                       ("raise_b_lip_lm_o", 38.0), ("raise_b_midlip_o", 19.0)],
    "mouthPressRight": [("lower_t_lip_rm", 16.0), ("lower_t_lip_rm_o", 16.0), ("lower_t_midlip", 8.0),
                        ("lower_t_midlip_o", 8.0), ("raise_b_lip_rm", 76.0), ("raise_b_midlip", 38.0),
                        ("raise_b_lip_rm_o", 38.0), ("raise_b_midlip_o", 19.0)],
    # protruded (half of pucker's) and open 3 mm (the gate of arkit.funnel), the corners in
    "mouthFunnel": [("push_t_lip", 87.5), ("push_b_lip", 87.5)]
                   + [(f, -12.0) for f in ("lower_t_midlip", "lower_t_lip_lm", "lower_t_lip_rm", "lower_t_midlip_o",
                                           "lower_t_lip_lm_o", "lower_t_lip_rm_o")]
                   + [(f, -57.0) for f in ("raise_b_midlip", "raise_b_lip_lm", "raise_b_lip_rm")]
                   + [(f, -28.5) for f in ("raise_b_midlip_o", "raise_b_lip_lm_o", "raise_b_lip_rm_o")]
                   + [(f, -30.0) for f in ("stretch_l_cornerlip", "stretch_r_cornerlip", "stretch_l_cornerlip_o",
                                           "stretch_r_cornerlip_o")],
    "mouthDimpleLeft": [("stretch_l_cornerlip_o", 60.0), ("stretch_l_cornerlip", 60.0), ("raise_l_cornerlip_o", 30.0),
                        ("raise_l_cornerlip", 30.0)],
    "mouthDimpleRight": [("stretch_r_cornerlip_o", 60.0), ("stretch_r_cornerlip", 60.0), ("raise_r_cornerlip_o", 30.0),
                         ("raise_r_cornerlip", 30.0)],
    "mouthShrugUpper": [("lower_t_midlip_o", -80.0), ("lower_t_lip_lm_o", -80.0), ("lower_t_lip_rm_o", -80.0),
                        ("lower_t_midlip", -40.0), ("lower_t_lip_lm", -40.0), ("lower_t_lip_rm", -40.0)],
    # the tongue forward over the lower teeth, the jaw a little open (MPEG-4 FAP 45 thrust_tongue_tip, MW)
    "tongueOut": [("thrust_tongue_tip", 380.0), ("open_jaw", 110.0)] + [(f, -JAW_SHARE * 110.0) for f in _LOWER],
}


# A target whose meaning is relative to another's pose (ARKit's mouthClose closes the lips of an open
# jaw): its displacement is the face at both poses minus the face at the other's alone.
RELATIVE_TO = {"mouthClose": "jawOpen"}


def morph_poses(kb) -> tuple[np.ndarray, np.ndarray]:
    """(on, off): (67, 68) FAP poses in TARGETS order; a target's displacement is face(on) - face(off)."""
    poses = {**arkit_poses(kb), **viseme_poses(kb)}
    on = np.stack([poses[n] + (poses[RELATIVE_TO[n]] if n in RELATIVE_TO else 0) for n in TARGETS])
    off = np.stack([poses[RELATIVE_TO[n]] if n in RELATIVE_TO else np.zeros(68) for n in TARGETS])
    return on, off


def arkit_poses(kb) -> dict[str, np.ndarray]:
    """ARKit blendshape -> its FAP pose (68,)."""
    by_param = _param_faps(kb)
    out = {}
    for name in ARKIT:
        v = np.zeros(68)
        if name in POSES:
            for fap, value in POSES[name]:
                v[faps.BY_NAME[fap].number - 1] += value
        else:
            # each of the control's terms carries an even share of the 1 (gates aside)
            terms = kb.arkit.controls.get(name) or []
            for t in terms:
                _set(v, kb, t.source, t.offset + 1.0 / (len(terms) * t.gain), by_param)
        out[name] = v
    return out


def viseme_poses(kb, lang: str = "it") -> dict[str, np.ndarray]:
    """Oculus viseme -> the FAP pose of the mean lip targets of its phonemes in ``lang`` (each vowel's
    apex over its consonant contexts, each consonant's over its vowel contexts; neutral emotion).
    A viseme without phonemes in ``lang`` takes the targets of its stand-in (names.VISEME_STAND_IN)."""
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
    for vis, other in VISEME_STAND_IN.items():
        if vis not in means and other in means:
            means[vis] = means[other]
    out = {}
    for vis in OCULUS:
        v = np.zeros(68)
        m = means.get(vis)
        if vis != kb.cues.pause and m is not None:              # the pause's viseme is the rest
            fap_values = weights.T @ np.nan_to_num(m)
            for num, x in zip(used, fap_values):
                v[num - 1] = x
        out[VISEME_TARGETS[vis]] = v
    return out


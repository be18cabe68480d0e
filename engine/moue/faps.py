"""The MPEG-4 FAP table (ISO/IEC 14496-2 FBA): number, name, unit, direction, feature point.

Source: docs/sources.md#mpeg4-fba (Visage FBA overview cross-checked with the visage SDK header,
a Cal3D Mpeg4FAPDesc table and Xface FapFile.cpp). This is the one vocabulary of FAP names in moue (style
lesson L2): the KB schemas take their FAP enum from here. Values are signed FAPU counts.
"""

from __future__ import annotations

from typing import NamedTuple


class Fap(NamedTuple):
    number: int
    name: str
    unit: str  # FAPU: MNS MW ENS ES IRISD AU; "-" for the high-level FAPs 1, 2
    bidirectional: bool
    direction: str
    feature_point: str


FAPS: tuple[Fap, ...] = (
    Fap(1, 'viseme', '-', False, '-', '-'),
    Fap(2, 'expression', '-', False, '-', '-'),
    Fap(3, 'open_jaw', 'MNS', False, 'down', '2.1'),
    Fap(4, 'lower_t_midlip', 'MNS', True, 'down', '2.2'),
    Fap(5, 'raise_b_midlip', 'MNS', True, 'up', '2.3'),
    Fap(6, 'stretch_l_cornerlip', 'MW', True, 'left', '2.4'),
    Fap(7, 'stretch_r_cornerlip', 'MW', True, 'right', '2.5'),
    Fap(8, 'lower_t_lip_lm', 'MNS', True, 'down', '2.6'),
    Fap(9, 'lower_t_lip_rm', 'MNS', True, 'down', '2.7'),
    Fap(10, 'raise_b_lip_lm', 'MNS', True, 'up', '2.8'),
    Fap(11, 'raise_b_lip_rm', 'MNS', True, 'up', '2.9'),
    Fap(12, 'raise_l_cornerlip', 'MNS', True, 'up', '2.4'),
    Fap(13, 'raise_r_cornerlip', 'MNS', True, 'up', '2.5'),
    Fap(14, 'thrust_jaw', 'MNS', False, 'forward', '2.1'),
    Fap(15, 'shift_jaw', 'MW', True, 'right', '2.1'),
    Fap(16, 'push_b_lip', 'MNS', True, 'forward', '2.3'),
    Fap(17, 'push_t_lip', 'MNS', True, 'forward', '2.2'),
    Fap(18, 'depress_chin', 'MNS', True, 'up', '2.10'),
    Fap(19, 'close_t_l_eyelid', 'IRISD', True, 'down', '3.1'),
    Fap(20, 'close_t_r_eyelid', 'IRISD', True, 'down', '3.2'),
    Fap(21, 'close_b_l_eyelid', 'IRISD', True, 'up', '3.3'),
    Fap(22, 'close_b_r_eyelid', 'IRISD', True, 'up', '3.4'),
    Fap(23, 'yaw_l_eyeball', 'AU', True, 'left', '3.5'),
    Fap(24, 'yaw_r_eyeball', 'AU', True, 'left', '3.6'),
    Fap(25, 'pitch_l_eyeball', 'AU', True, 'down', '3.5'),
    Fap(26, 'pitch_r_eyeball', 'AU', True, 'down', '3.6'),
    Fap(27, 'thrust_l_eyeball', 'ES', True, 'forward', '3.5'),
    Fap(28, 'thrust_r_eyeball', 'ES', True, 'forward', '3.6'),
    Fap(29, 'dilate_l_pupil', 'IRISD', True, 'growing', '3.5'),
    Fap(30, 'dilate_r_pupil', 'IRISD', True, 'growing', '3.6'),
    Fap(31, 'raise_l_i_eyebrow', 'ENS', True, 'up', '4.1'),
    Fap(32, 'raise_r_i_eyebrow', 'ENS', True, 'up', '4.2'),
    Fap(33, 'raise_l_m_eyebrow', 'ENS', True, 'up', '4.3'),
    Fap(34, 'raise_r_m_eyebrow', 'ENS', True, 'up', '4.4'),
    Fap(35, 'raise_l_o_eyebrow', 'ENS', True, 'up', '4.5'),
    Fap(36, 'raise_r_o_eyebrow', 'ENS', True, 'up', '4.6'),
    Fap(37, 'squeeze_l_eyebrow', 'ES', True, 'right', '4.1'),
    Fap(38, 'squeeze_r_eyebrow', 'ES', True, 'left', '4.2'),
    Fap(39, 'puff_l_cheek', 'ES', True, 'left', '5.1'),
    Fap(40, 'puff_r_cheek', 'ES', True, 'right', '5.2'),
    Fap(41, 'lift_l_cheek', 'ENS', False, 'up', '5.3'),
    Fap(42, 'lift_r_cheek', 'ENS', False, 'up', '5.4'),
    Fap(43, 'shift_tongue_tip', 'MW', True, 'right', '6.1'),
    Fap(44, 'raise_tongue_tip', 'MNS', True, 'up', '6.1'),
    Fap(45, 'thrust_tongue_tip', 'MW', True, 'forward', '6.1'),
    Fap(46, 'raise_tongue', 'MNS', True, 'up', '6.2'),
    Fap(47, 'tongue_roll', 'AU', False, 'concave up', '6.3/6.4'),
    Fap(48, 'head_pitch', 'AU', True, 'down', '7.1'),
    Fap(49, 'head_yaw', 'AU', True, 'left', '7.1'),
    Fap(50, 'head_roll', 'AU', True, 'right', '7.1'),
    Fap(51, 'lower_t_midlip_o', 'MNS', True, 'down', '8.1'),
    Fap(52, 'raise_b_midlip_o', 'MNS', True, 'up', '8.2'),
    Fap(53, 'stretch_l_cornerlip_o', 'MW', True, 'left', '8.3'),
    Fap(54, 'stretch_r_cornerlip_o', 'MW', True, 'right', '8.4'),
    Fap(55, 'lower_t_lip_lm_o', 'MNS', True, 'down', '8.5'),
    Fap(56, 'lower_t_lip_rm_o', 'MNS', True, 'down', '8.6'),
    Fap(57, 'raise_b_lip_lm_o', 'MNS', True, 'up', '8.7'),
    Fap(58, 'raise_b_lip_rm_o', 'MNS', True, 'up', '8.8'),
    Fap(59, 'raise_l_cornerlip_o', 'MNS', True, 'up', '8.3'),
    Fap(60, 'raise_r_cornerlip_o', 'MNS', True, 'up', '8.4'),
    Fap(61, 'stretch_l_nose', 'ENS', True, 'left', '9.1'),
    Fap(62, 'stretch_r_nose', 'ENS', True, 'right', '9.2'),
    Fap(63, 'raise_nose', 'ENS', True, 'up', '9.3'),
    Fap(64, 'bend_nose', 'ENS', True, 'right', '9.3'),
    Fap(65, 'raise_l_ear', 'ENS', True, 'up', '10.1'),
    Fap(66, 'raise_r_ear', 'ENS', True, 'up', '10.2'),
    Fap(67, 'pull_l_ear', 'ENS', True, 'left', '10.3'),
    Fap(68, 'pull_r_ear', 'ENS', True, 'right', '10.4'),
)

BY_NAME: dict[str, Fap] = {f.name: f for f in FAPS}
BY_NUMBER: dict[int, Fap] = {f.number: f for f in FAPS}
NAMES: tuple[str, ...] = tuple(f.name for f in FAPS)
N_FAPS = 68

# Xface/MPEG-4 range bound used for validation: FAP values are 10-bit+ signed counts; no real face moves
# a feature point more than this many FAPU (the neutral face measures 1024 FAPU across its reference distance).
FAP_LIMIT = 4096
# Rotations (head 48-50, eyeballs 23-26, tongue roll 47) are in AU = 1e-5 rad, not in FAPU: Greta's head
# action units reach 60,000 AU (AU51/AU55: 0.6 rad). No head or eyeball turns more than a quarter turn.
ANGLE_LIMIT = 157_080            # pi/2 rad


def limit_of(number: int) -> int:
    """The largest magnitude a FAP's value can take on a face (FAPU, or AU for the rotations)."""
    return ANGLE_LIMIT if BY_NUMBER[number].unit == "AU" else FAP_LIMIT


_RESOLVED: dict = {}


def resolve(ref: int | str) -> Fap | None:
    """A FAP by number (1-68) or canonical name; None when unknown."""
    hit = _RESOLVED.get((type(ref), ref))
    if hit is not None:
        return hit
    fap = _resolve(ref)
    if fap is not None:
        _RESOLVED[(type(ref), ref)] = fap
    return fap


def _resolve(ref):
    if isinstance(ref, bool):
        return None
    if isinstance(ref, int):
        return BY_NUMBER.get(ref)
    if isinstance(ref, str) and ref.isdigit():  # a YAML key written as a number
        return BY_NUMBER.get(int(ref))
    return BY_NAME.get(ref)

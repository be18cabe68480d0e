# yaml-language-server: $schema=../../schemas/targets-arkit.schema.json
# ARKit's 52 blendshapes from moue's face (docs/avatars.md): each control is the sum of its terms,
# gain x (source - offset), clamped to 0..1. A source is a lip parameter (mm, read back from the FAP
# that expressions/face.yaml drives with it), `opening` (ULH + LLH, mm; negative = compression),
# `protrusion` ((UP + LP) / 2, mm) or a FAP (FAPU). Controls left out (or []) stay 0.
# Retune a gain here, then `moue validate`; `moue explain DOC --at T --control NAME` shows the terms.
provenance:
  kind: proposed
  source: "correspondences: docs/sources.md#avatar-formats (ARKit / FAP table); directions: MPEG-4 FAP directions (docs/sources.md#mpeg4-fba)"
  rule: "gains put 1.0 near the extreme of the measured Italian targets (Greta LipData.xml through face.yaml): JAW 25 mm, opening compression 4 mm, protrusion 2 mm, corner FAPs 150 FAPU; an upper eyelid 1024 IRISD units down = on the lower lid, a closed eye (moue.player geometry: the neutral lid opening is one iris diameter; issue 35: at 512 the eye was half closed); eye and head angles 0.3 rad"
  notes: "Proposed normalisations, to be calibrated on a rig; the directions follow the standard."
controls:
  jawOpen:
    - {id: arkit.jaw_open, from: JAW, gain: 0.04}
  jawForward:
    - {id: arkit.jaw_forward, from: thrust_jaw, gain: 0.0033}
  jawLeft:
    - {id: arkit.jaw_left, from: shift_jaw, gain: -0.005}      # shift_jaw + = to the face's right
  jawRight:
    - {id: arkit.jaw_right, from: shift_jaw, gain: 0.005}
  mouthClose:                       # lips together while the jaw is open: a closure holds the jaw's share
    - {id: arkit.close, from: JAW, gain: 0.04, gate: {from: opening, below: 0.5}}
  mouthPressLeft:                   # lips compressed (paper §8): 0.25 a mm of compression; lips that only
    - {id: arkit.press_l, from: opening, gain: -0.25, gate: {from: opening, below: 0.0}}    # touch are the rest pose
  mouthPressRight:                  # (issue 31: 0.5 at touching left a neutral, silent face pressing its lips)
    - {id: arkit.press_r, from: opening, gain: -0.25, gate: {from: opening, below: 0.0}}
  mouthPucker:                      # protruded and narrowed lips (/u/, /o/, /S/)
    - {id: arkit.pucker, from: protrusion, gain: 0.5}
    - {id: arkit.pucker_narrow, from: LW, gain: -0.08}
  mouthFunnel:                      # protruded and open (/o/, /w/ before an open vowel)
    - {id: arkit.funnel, from: protrusion, gain: 0.4, gate: {from: opening, above: 3.0}}
  mouthStretchLeft:
    - {id: arkit.stretch_l, from: stretch_l_cornerlip_o, gain: 0.01}
  mouthStretchRight:
    - {id: arkit.stretch_r, from: stretch_r_cornerlip_o, gain: 0.01}
  mouthSmileLeft:                   # corners raised (AU12): the lips' CR and the expressions
    - {id: arkit.smile_l, from: raise_l_cornerlip_o, gain: 0.0067}
  mouthSmileRight:
    - {id: arkit.smile_r, from: raise_r_cornerlip_o, gain: 0.0067}
  mouthFrownLeft:
    - {id: arkit.frown_l, from: raise_l_cornerlip_o, gain: -0.0067}
  mouthFrownRight:
    - {id: arkit.frown_r, from: raise_r_cornerlip_o, gain: -0.0067}
  mouthDimpleLeft: []               # no FAP pulls the corners back without stretching: left at 0
  mouthDimpleRight: []
  mouthLeft:                        # the whole mouth to the face's left: the corners' difference
    - {id: arkit.mouth_left_l, from: stretch_l_cornerlip, gain: 0.0025}
    - {id: arkit.mouth_left_r, from: stretch_r_cornerlip, gain: -0.0025}
  mouthRight:
    - {id: arkit.mouth_right_r, from: stretch_r_cornerlip, gain: 0.0025}
    - {id: arkit.mouth_right_l, from: stretch_l_cornerlip, gain: -0.0025}
  # lower_t_* + = down: the upper lip up is its negative. From the inner contour: the outer one also
  # carries the lips' base tension while speaking (expressions/face.yaml speaking.tension), a thinner
  # lip, not a lowered one; the rig's upper-lip shape moves the lip as a whole
  mouthUpperUpLeft:
    - {id: arkit.upper_up_l, from: lower_t_lip_lm, gain: -0.0067}
  mouthUpperUpRight:
    - {id: arkit.upper_up_r, from: lower_t_lip_rm, gain: -0.0067}
  # raise_b_* + = up: the lower lip down is its negative. ARKit's jawOpen takes the lower lip with the jaw,
  # so mouthLowerDown is the inner lower lip beyond the jaw's share of it (0.9 of open_jaw, the lower
  # incisors' share in moue's face; issue 35: reading the lip alone opened a rig's mouth twice, once by
  # jawOpen and once more by mouthLowerDown)
  mouthLowerDownLeft:
    - {id: arkit.lower_down_l, from: raise_b_lip_lm, gain: -0.0033}
    - {id: arkit.lower_down_l_jaw, from: open_jaw, gain: -0.00297}
  mouthLowerDownRight:
    - {id: arkit.lower_down_r, from: raise_b_lip_rm, gain: -0.0033}
    - {id: arkit.lower_down_r_jaw, from: open_jaw, gain: -0.00297}
  mouthRollLower:                   # the lower lip drawn back and in (/f/ /v/: the lip under the teeth)
    - {id: arkit.roll_lower, from: LP, gain: -0.5}
  mouthRollUpper:
    - {id: arkit.roll_upper, from: UP, gain: -0.4}
  mouthShrugLower:                  # the chin boss up (AU17, FAP 18)
    - {id: arkit.shrug_lower, from: depress_chin, gain: 0.005}
  mouthShrugUpper: []
  eyeBlinkLeft:
    - {id: arkit.blink_l, from: close_t_l_eyelid, gain: 0.000977}
  eyeBlinkRight:
    - {id: arkit.blink_r, from: close_t_r_eyelid, gain: 0.000977}
  eyeSquintLeft:                    # the lower lid raised
    - {id: arkit.squint_l, from: close_b_l_eyelid, gain: 0.0033}
  eyeSquintRight:
    - {id: arkit.squint_r, from: close_b_r_eyelid, gain: 0.0033}
  eyeWideLeft:
    - {id: arkit.wide_l, from: close_t_l_eyelid, gain: -0.005}
  eyeWideRight:
    - {id: arkit.wide_r, from: close_t_r_eyelid, gain: -0.005}
  eyeLookOutLeft:                   # yaw + = to the face's left: outwards for the left eye
    - {id: arkit.look_out_l, from: yaw_l_eyeball, gain: 0.0000333}
  eyeLookInLeft:
    - {id: arkit.look_in_l, from: yaw_l_eyeball, gain: -0.0000333}
  eyeLookInRight:
    - {id: arkit.look_in_r, from: yaw_r_eyeball, gain: 0.0000333}
  eyeLookOutRight:
    - {id: arkit.look_out_r, from: yaw_r_eyeball, gain: -0.0000333}
  eyeLookDownLeft:                  # pitch + = down
    - {id: arkit.look_down_l, from: pitch_l_eyeball, gain: 0.0000333}
  eyeLookUpLeft:
    - {id: arkit.look_up_l, from: pitch_l_eyeball, gain: -0.0000333}
  eyeLookDownRight:
    - {id: arkit.look_down_r, from: pitch_r_eyeball, gain: 0.0000333}
  eyeLookUpRight:
    - {id: arkit.look_up_r, from: pitch_r_eyeball, gain: -0.0000333}
  browInnerUp:
    - {id: arkit.brow_inner_l, from: raise_l_i_eyebrow, gain: 0.0025}
    - {id: arkit.brow_inner_r, from: raise_r_i_eyebrow, gain: 0.0025}
  browDownLeft:
    - {id: arkit.brow_down_l, from: raise_l_m_eyebrow, gain: -0.005}
    - {id: arkit.brow_squeeze_l, from: squeeze_l_eyebrow, gain: 0.0033}
  browDownRight:
    - {id: arkit.brow_down_r, from: raise_r_m_eyebrow, gain: -0.005}
    - {id: arkit.brow_squeeze_r, from: squeeze_r_eyebrow, gain: 0.0033}
  browOuterUpLeft:
    - {id: arkit.brow_outer_l, from: raise_l_o_eyebrow, gain: 0.005}
  browOuterUpRight:
    - {id: arkit.brow_outer_r, from: raise_r_o_eyebrow, gain: 0.005}
  cheekPuff:
    - {id: arkit.puff_l, from: puff_l_cheek, gain: 0.0025}
    - {id: arkit.puff_r, from: puff_r_cheek, gain: 0.0025}
  cheekSquintLeft:
    - {id: arkit.cheek_l, from: lift_l_cheek, gain: 0.005}
  cheekSquintRight:
    - {id: arkit.cheek_r, from: lift_r_cheek, gain: 0.005}
  noseSneerLeft:                    # AU9: the nostril wing up and out
    - {id: arkit.sneer_l, from: stretch_l_nose, gain: 0.005}
    - {id: arkit.sneer_l_tip, from: raise_nose, gain: 0.0025}
  noseSneerRight:
    - {id: arkit.sneer_r, from: stretch_r_nose, gain: 0.005}
    - {id: arkit.sneer_r_tip, from: raise_nose, gain: 0.0025}
  tongueOut: []                     # moue writes no tongue FAPs

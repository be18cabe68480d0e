# yaml-language-server: $schema=../schemas/actions.schema.json
# FACS action units as MPEG-4 FAP sets, imported from aulibrary.xml by
# `moue kb import-greta-actions` (do not edit by hand; re-run the importer).
provenance:
  kind: published
  source: "Greta aulibrary.xml (isir/greta bin/BehaviorRealizer/BehaviorLexicon/, commit 48345c53)"
  rule: "FAP numbers written as MPEG-4 names (docs/sources.md#mpeg4-fba); region = the face region of most of the action's FAPs"
  notes: "Greta project, LGPL-3.0 / GPL-3.0; keep this attribution."
actions:
  AU1:
    region: brows
    faps: {raise_l_i_eyebrow: 370, raise_r_i_eyebrow: 370, raise_l_m_eyebrow: 250, raise_r_m_eyebrow: 250, raise_l_o_eyebrow: 50, raise_r_o_eyebrow: 50}
  AU2:
    region: brows
    faps: {raise_l_i_eyebrow: 90, raise_r_i_eyebrow: 90, raise_l_m_eyebrow: 310, raise_r_m_eyebrow: 270, raise_l_o_eyebrow: 360, raise_r_o_eyebrow: 360}
  AU4:
    region: brows
    faps: {raise_l_i_eyebrow: -195, raise_r_i_eyebrow: -195, raise_l_m_eyebrow: -195, raise_r_m_eyebrow: -195, squeeze_l_eyebrow: 150, squeeze_r_eyebrow: 150}
  AU5:
    region: eyes
    faps: {close_t_l_eyelid: -450, close_t_r_eyelid: -450}
  AU6:
    region: cheeks
    faps: {close_b_l_eyelid: 100, close_b_r_eyelid: 100, puff_l_cheek: -100, puff_r_cheek: -100, lift_l_cheek: 400, lift_r_cheek: 400}
  AU7:
    region: eyes
    faps: {close_t_l_eyelid: 130, close_t_r_eyelid: 130, close_b_l_eyelid: 650, close_b_r_eyelid: 650}
  AU10:
    region: mouth
    faps: {lower_t_midlip: -195, raise_b_midlip: 26, lower_t_lip_lm: -600, lower_t_lip_rm: -600, raise_b_lip_lm: 30, raise_b_lip_rm: 30, lower_t_midlip_o: -138, raise_b_midlip_o: 24, lower_t_lip_lm_o: -130, lower_t_lip_rm_o: -182, raise_b_lip_lm_o: 20, raise_b_lip_rm_o: 20, stretch_l_nose: 60, stretch_r_nose: 60}
  AU12:
    region: mouth
    faps: {lower_t_midlip: -74, raise_b_midlip: 104, stretch_l_cornerlip: 80, stretch_r_cornerlip: 101, lower_t_lip_lm: -50, lower_t_lip_rm: -46, raise_b_lip_lm: 130, raise_b_lip_rm: 138, raise_l_cornerlip: 156, raise_r_cornerlip: 130, puff_l_cheek: 50, puff_r_cheek: 50, lower_t_midlip_o: 33, raise_b_midlip_o: 89, stretch_l_cornerlip_o: 150, stretch_r_cornerlip_o: 150, raise_b_lip_lm_o: 176, raise_b_lip_rm_o: 189, raise_l_cornerlip_o: 300, raise_r_cornerlip_o: 300}
  AU14:
    region: mouth
    faps: {raise_b_midlip: 350, push_t_lip: -420, lower_t_midlip_o: 250, raise_b_midlip_o: 190, stretch_l_cornerlip_o: 50, stretch_r_cornerlip_o: 50, lower_t_lip_lm_o: 30, lower_t_lip_rm_o: 60, raise_l_cornerlip_o: 210, raise_r_cornerlip_o: 210}
  AU15:
    region: mouth
    faps: {lower_t_midlip: 9, raise_b_midlip: 18, lower_t_lip_lm: -50, lower_t_lip_rm: -50, raise_b_lip_lm: 100, raise_b_lip_rm: 100, raise_l_cornerlip: -220, raise_r_cornerlip: -220, lower_t_midlip_o: 112, raise_b_midlip_o: 167, stretch_l_cornerlip_o: -20, stretch_r_cornerlip_o: 20, lower_t_lip_lm_o: 150, lower_t_lip_rm_o: 150, raise_b_lip_lm_o: 75, raise_b_lip_rm_o: 75, raise_l_cornerlip_o: -350, raise_r_cornerlip_o: -350}
  AU16:
    region: mouth
    faps: {raise_b_midlip: -383, raise_b_lip_lm: -450, raise_b_lip_rm: -441, push_b_lip: 340, raise_b_midlip_o: -178, raise_b_lip_lm_o: -314, raise_b_lip_rm_o: -314}
  AU17:
    region: mouth
    faps: {raise_b_midlip: 37, raise_b_lip_lm: 35, raise_b_lip_rm: 73, push_b_lip: 115, depress_chin: 420, raise_b_midlip_o: 204, raise_b_lip_lm_o: 100, raise_b_lip_rm_o: 171}
  AU18:
    region: mouth
    faps: {push_b_lip: 400, push_t_lip: 240, stretch_l_cornerlip_o: -100, stretch_r_cornerlip_o: -150, lower_t_lip_lm_o: 40, lower_t_lip_rm_o: 40, raise_b_lip_lm_o: 340, raise_b_lip_rm_o: 340}
  AU20:
    region: mouth
    faps: {stretch_l_cornerlip: 130, stretch_r_cornerlip: 130, lower_t_midlip_o: 50, raise_b_midlip_o: 130, stretch_l_cornerlip_o: 130, stretch_r_cornerlip_o: 130, lower_t_lip_lm_o: 80, lower_t_lip_rm_o: 80, raise_b_lip_lm_o: 700, raise_b_lip_rm_o: 700, stretch_l_nose: 26, stretch_r_nose: 26}
  AU22:
    region: mouth
    faps: {lower_t_midlip: -270, raise_b_midlip: -480, stretch_l_cornerlip: -400, stretch_r_cornerlip: -400, lower_t_lip_lm: -620, lower_t_lip_rm: -620, raise_b_lip_lm: -630, raise_b_lip_rm: -680, push_b_lip: 210, push_t_lip: 100, lower_t_midlip_o: 10, raise_b_midlip_o: -224, stretch_l_cornerlip_o: -130, stretch_r_cornerlip_o: -130, lower_t_lip_lm_o: -60, lower_t_lip_rm_o: -60, raise_b_lip_lm_o: 540, raise_b_lip_rm_o: 540, stretch_l_nose: -20, stretch_r_nose: -20, raise_nose: -10}
  AU23:
    region: mouth
    faps: {lower_t_midlip: -10, raise_b_midlip: 162, lower_t_lip_lm: -290, lower_t_lip_rm: -290, raise_b_lip_lm: 182, raise_b_lip_rm: 182, push_b_lip: -170, push_t_lip: -330, lower_t_midlip_o: 50, raise_b_midlip_o: 330, lower_t_lip_lm_o: 200, lower_t_lip_rm_o: 200, raise_b_lip_lm_o: 609, raise_b_lip_rm_o: 609}
  AU24:
    region: mouth
    faps: {lower_t_midlip: 10, raise_b_midlip: -130, lower_t_lip_lm: -290, lower_t_lip_rm: -290, raise_b_lip_lm: 130, raise_b_lip_rm: 130, lower_t_midlip_o: 320, raise_b_midlip_o: 280, lower_t_lip_lm_o: 140, lower_t_lip_rm_o: 140, raise_b_lip_lm_o: 210, raise_b_lip_rm_o: 210}
  AU25:
    region: mouth
    faps: {lower_t_midlip: -100, raise_b_midlip: -206, lower_t_lip_lm: -55, lower_t_lip_rm: -55, raise_b_lip_lm: -230, raise_b_lip_rm: -230, lower_t_midlip_o: -24, raise_b_midlip_o: -184, lower_t_lip_lm_o: -12, lower_t_lip_rm_o: -12, raise_b_lip_lm_o: -160, raise_b_lip_rm_o: -160}
  AU26:
    region: mouth
    faps: {open_jaw: 220, lower_t_midlip: -100, raise_b_midlip: -557, lower_t_lip_lm: -55, lower_t_lip_rm: -55, raise_b_lip_lm: -620, raise_b_lip_rm: -620, depress_chin: 220, lift_l_cheek: 220, lift_r_cheek: 220, lower_t_midlip_o: -24, raise_b_midlip_o: -400, lower_t_lip_lm_o: -12, lower_t_lip_rm_o: -12, raise_b_lip_lm_o: -433, raise_b_lip_rm_o: -433}
  AU27:
    region: mouth
    faps: {open_jaw: 800, lower_t_midlip: -175, raise_b_midlip: -1170, lower_t_lip_lm: -125, lower_t_lip_rm: -125, raise_b_lip_lm: -1290, raise_b_lip_rm: -1290, depress_chin: 250, lift_l_cheek: 300, lift_r_cheek: 300, lower_t_midlip_o: -54, raise_b_midlip_o: -550, stretch_l_cornerlip_o: -60, stretch_r_cornerlip_o: -60, lower_t_lip_lm_o: -50, lower_t_lip_rm_o: -50, raise_b_lip_lm_o: -570, raise_b_lip_rm_o: -570}
  AU29:
    region: jaw
    faps: {thrust_jaw: 180}
  AU30:
    region: jaw
    faps: {shift_jaw: 210}
  AU32:
    region: mouth
    faps: {raise_b_midlip: 350, stretch_l_cornerlip: 380, stretch_r_cornerlip: -90, lower_t_lip_lm: -30, lower_t_lip_rm: -30, raise_b_lip_lm: -480, raise_b_lip_rm: 30, raise_r_cornerlip: 180, thrust_jaw: -100, push_b_lip: -370, push_t_lip: -420, raise_tongue_tip: -350, tongue_roll: -40, lower_t_midlip_o: -50, stretch_l_cornerlip_o: -10, lower_t_lip_rm_o: 30}
  AU34:
    region: cheeks
    faps: {puff_l_cheek: 200, puff_r_cheek: 200}
  AU35:
    region: cheeks
    faps: {puff_l_cheek: -300, puff_r_cheek: -200}
  AU38:
    region: nose
    faps: {stretch_l_nose: 100, stretch_r_nose: 100}
  AU39:
    region: nose
    faps: {stretch_l_nose: -70, stretch_r_nose: -70}
  AU43:
    region: eyes
    faps: {close_t_l_eyelid: 940, close_t_r_eyelid: 940, close_b_l_eyelid: 200, close_b_r_eyelid: 200}
  AU51:
    region: head
    faps: {head_yaw: 60000}
  AU52:
    region: head
    faps: {head_yaw: -60000}
  AU53:
    region: head
    faps: {head_pitch: -25090}
  AU54:
    region: head
    faps: {head_pitch: 36000}
  AU55:
    region: head
    faps: {head_roll: -60000}
  AU56:
    region: head
    faps: {head_roll: 60000}
  AU57:
    region: head
    faps: {head_pitch: 36000}
  AU58:
    region: head
    faps: {head_pitch: -25090}
  AU61:
    region: eyes
    faps: {yaw_l_eyeball: 60000, yaw_r_eyeball: 60000}
  AU62:
    region: eyes
    faps: {yaw_l_eyeball: -60000, yaw_r_eyeball: -60000}
  AU63:
    region: eyes
    faps: {close_t_l_eyelid: -700, close_t_r_eyelid: -700, close_b_l_eyelid: 230, close_b_r_eyelid: 230, pitch_l_eyeball: -40000, pitch_r_eyeball: -40000}
  AU64:
    region: eyes
    faps: {close_t_l_eyelid: 260, close_t_r_eyelid: 260, close_b_l_eyelid: -450, close_b_r_eyelid: -450, pitch_l_eyeball: 40000, pitch_r_eyeball: 40000}

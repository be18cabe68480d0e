# yaml-language-server: $schema=../../schemas/targets-cues.schema.json
# Visemes and mouth cues (docs/avatars.md). Per language, which phonemes show which Oculus viseme (the
# MPEG-4 viseme set, docs/sources.md#mpeg4-fba FAP 1); the other targets' names follow from the viseme; Rhubarb's
# open vowel shapes are chosen by the lip opening the lip model computed (ULH + LLH at the phone's
# widest frame). A new language adds its entry under `languages` (without one, its cues come from the
# lip shapes, `from_shapes`).
provenance:
  kind: published
  source: "viseme classes: MPEG-4 FAP 1 / Oculus visemes (docs/sources.md#mpeg4-fba, docs/sources.md#avatar-formats); Rhubarb shapes and their Preston Blair names, Polly viseme letters, TalkingHead strings: docs/sources.md#avatar-formats"
  rule: "phoneme -> viseme by place and manner of articulation (docs/sources.md, the manifests' IPA); opening thresholds proposed: 9 mm wide open (Rhubarb D), 4 mm open (C), below: slightly open (B)"
pause: sil                          # the viseme of pauses and gaps
min_hold: 0.08                      # s: 2 frames at 25 fps (Rhubarb #147; HeadAudio #3 found ~0.12 s natural)
# Kept however short: closures and the lip-under-teeth must be seen, and so must every vowel (issue 31:
# with only PP and FF kept, Festival's short vowels of examples/anger.apml merged into the PP before them,
# 4 of its 10 vowels fell inside a closed cue and "bello" was one PP). The hold merges consonants only.
protected: [PP, FF, aa, E, ih, oh, ou]
languages:
  it:
    sil: []
    PP: [p, b, m]
    FF: [f, v, nf]
    TH: []
    DD: [t, d, ts, dz]
    kk: [k, g, ng]
    CH: [tS, dZ, S, Z]
    SS: [s, z]
    nn: [n, l, J, L]
    RR: [r]
    aa: [a]
    E: [e, E]
    ih: [i, j]
    oh: [o, O]
    ou: [u, w]
  en:
    sil: []
    PP: [p, b, m, em]
    FF: [f, v]
    TH: [th, dh]
    DD: [t, d, dx]
    kk: [k, g, ng, hh, hv]
    CH: [sh, zh, ch, jh]
    SS: [s, z]
    nn: [n, en, nx, l, el]
    RR: [r, er, axr]
    aa: [aa, ae, ah, ay, aw]
    E: [eh, ey, ax]
    ih: [iy, ih, y]
    oh: [ao, ow, oy]
    ou: [uw, uh, w]
  cs:
    sil: []
    PP: [p, b, m]
    FF: [f, v]
    TH: []
    DD: [t, d, c, dz, "t~", "d~"]
    kk: [k, g, "n*", ch, h, "_"]
    CH: ["c~", "dz~", "s~", "z~"]
    SS: [s, z]
    nn: [n, l, "n~"]
    RR: [r, "r~", "r~*"]
    aa: [a, "a:"]
    E: [e, "e:"]
    ih: [i, "i:", j]
    oh: [o, "o:"]
    ou: [u, "u:"]
  es:                 # by place and manner (moue kb new es --espeak; rules/ipa-features.yaml)
    sil: []
    PP: ["b", "m", "p", "β"]
    FF: ["f"]
    TH: ["ð", "θ"]
    DD: ["d", "t"]
    kk: ["k", "x", "ɣ"]
    CH: ["tʃ", "ʝ"]
    SS: ["s"]
    nn: ["l", "n", "ɲ", "ʎ"]
    RR: ["ɾ"]
    aa: ["a"]
    E: ["e", "ɛ"]
    ih: ["j", "i", "ɪ"]
    oh: ["o"]
    ou: ["w", "u"]
  de:                 # by place and manner (moue kb new de --espeak; rules/ipa-features.yaml)
    sil: []
    PP: ["b", "m", "p"]
    FF: ["f", "v"]
    TH: []
    DD: ["d", "t", "ts"]
    kk: ["h", "k", "ɡ"]
    CH: ["ç", "ʃ"]
    SS: ["s", "z"]
    nn: ["l", "n"]
    RR: ["r", "ɾ"]
    aa: ["a", "ɑ"]
    E: ["e", "ə", "ɛ", "ɜ"]
    ih: ["j", "i", "ɪ"]
    oh: ["o", "ø", "œ", "ɔ"]
    ou: ["y", "ʊ"]
  ja:                 # by place and manner (moue kb new ja --espeak; rules/ipa-features.yaml)
    sil: []
    PP: ["b", "m", "p", "ɸ"]
    FF: []
    TH: []
    DD: ["d", "t", "ts"]
    kk: ["h", "k", "ɡ"]
    CH: ["tɕ", "ç", "ɕ"]
    SS: ["s"]
    nn: ["n"]
    RR: ["ɽ"]
    aa: ["a"]
    E: ["e"]
    ih: ["j", "i", "ɯ"]
    oh: ["o"]
    ou: ["w", "u"]
rhubarb:
  sil: X
  PP: A
  FF: G
  TH: B
  DD: B
  kk: B
  CH: B
  SS: B
  nn: H
  RR: B
  aa: [{min: 9.0, cue: D}, {min: 4.0, cue: C}, {min: -100, cue: B}]
  E: [{min: 4.0, cue: C}, {min: -100, cue: B}]
  ih: B
  oh: E
  ou: F
preston_blair: {A: MBP, B: etc, C: E, D: AI, E: O, F: U, G: FV, H: L, X: rest}
polly: {sil: sil, PP: p, FF: f, TH: T, DD: t, kk: k, CH: S, SS: s, nn: t, RR: r, aa: a, E: e, ih: i, oh: o, ou: u}
# --format talkinghead: the mouth moves by one track, the ARKit blendshapes (moue's emotional lips; the
# visemes would lose the emotion), as TalkingHead plays both at once (docs/avatars.md)
talkinghead_mouth: blendshapes
talkinghead: {sil: sil, PP: PP, FF: FF, TH: TH, DD: DD, kk: kk, CH: CH, SS: SS, nn: nn, RR: RR, aa: aa, E: E, ih: I, oh: O, ou: U}
from_shapes:                        # a frame's Rhubarb cue from its ARKit weights (no phonemes known), first match
  - {id: shape.closed, cue: A, when: {mouthClose: {ge: 0.2}}}
  - {id: shape.pressed, cue: A, when: {mouthPressLeft: {ge: 0.5}}}
  - {id: shape.under_teeth, cue: G, when: {mouthRollLower: {ge: 0.3}}}
  - {id: shape.puckered, cue: F, when: {mouthPucker: {ge: 0.5}}}
  - {id: shape.rounded, cue: E, when: {mouthPucker: {ge: 0.3}}}
  - {id: shape.wide_open, cue: D, when: {jawOpen: {ge: 0.6}}}
  - {id: shape.open, cue: C, when: {jawOpen: {ge: 0.35}}}
  - {id: shape.rest, cue: X, when: {jawOpen: {lt: 0.04}, mouthPressLeft: {lt: 0.3}}}
  - {id: shape.slightly_open, cue: B}
oculus_of_shape: {A: PP, B: DD, C: E, D: aa, E: oh, F: ou, G: FF, H: nn, X: sil}   # for cues found from the shapes

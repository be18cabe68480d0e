# yaml-language-server: $schema=../schemas/derivation.schema.json
# Derive the six emotional viseme tables from neutral (`moue kb derive-emotions`), because the measured
# per-emotion ELITE tables of paper §6 are not published (docs/sources.md#gaps, gap 1). Each rule encodes the
# DIRECTION of a published finding; the MAGNITUDES are proposed (no per-emotion mm values are known).
# Lip opening keeps its phonetic distinctions while the corners carry the emotion (docs/sources.md#padova-emotions):
# openings are scaled (positive values only, so closures stay closed), width and corners shifted.
# A user with measured tables lists them in the language manifest instead; they are used unchanged.
provenance:
  kind: derived
  source: "directions: docs/sources.md#padova-emotions (Magno Caldognetto et al. 2003-2004; FACS), paper §9 (joy and disgust reduce lip opening); magnitudes proposed"
  rule: "value' = value x scale + add on apex and middle values, rules applied in order"
emotions:
  joy:
    rules:
      - id: joy.opening
        params: {ULH: {scale: 0.8, positive_only: true}, LLH: {scale: 0.8, positive_only: true}, JAW: {scale: 0.9}}
        finding: "LO of /a/ decreases in joy (docs/sources.md#padova-emotions; paper §9 Fig. 8: joy reduces the lip opening of /'aba/)"
      - id: joy.corners
        params: {LW: {add: 0.8}, CR: {add: 0.5}, UP: {add: -0.2}}
        finding: "corners raised and pulled back (AU12): LW increases, ULP tends negative (docs/sources.md#padova-emotions)"
  surprise:
    rules:
      - id: surprise.opening
        params: {ULH: {scale: 1.2, positive_only: true}, LLH: {scale: 1.2, positive_only: true}, JAW: {scale: 1.2}}
        finding: "LO increases (jaw drop, AU26/27) (docs/sources.md#padova-emotions)"
      - id: surprise.width
        params: {LW: {add: -0.3}}
        finding: "LW decreases slightly: oval mouth (docs/sources.md#padova-emotions)"
  fear:
    rules:
      - id: fear.width
        params: {LW: {add: 0.6}}
        finding: "corners stretched horizontally (AU20): LW increases (docs/sources.md#padova-emotions)"
      - id: fear.opening
        params: {ULH: {scale: 1.05, positive_only: true}, LLH: {scale: 1.05, positive_only: true}}
        finding: "LO medium to high (docs/sources.md#padova-emotions)"
  anger:
    rules:
      - id: anger.opening
        params: {ULH: {scale: 0.8, positive_only: true}, LLH: {scale: 0.8, positive_only: true}, JAW: {scale: 0.85}}
        finding: "lips tensed or pressed (AU23/24): LO reduced in 'cold' anger (docs/sources.md#padova-emotions)"
      - id: anger.width
        params: {LW: {add: 0.2}, UP: {add: -0.1}}
        finding: "tensed lips, squared mouth (docs/sources.md#padova-emotions)"
  disgust:
    rules:
      - id: disgust.lips
        params: {ULH: {scale: 1.1, positive_only: true}, LLH: {scale: 0.6, positive_only: true}, JAW: {scale: 0.8}}
        finding: "upper lip raised (AU10), LO reduced (docs/sources.md#padova-emotions; paper §9 Fig. 9: disgust reduces the lip opening of /mamma/)"
      - id: disgust.lower_lip
        params: {LP: {add: 0.3}, CR: {add: -0.3}}
        finding: "the lower lip may protrude or evert (docs/sources.md#padova-emotions, Ekman & Friesen)"
  sadness:
    rules:
      - id: sadness.amplitude
        params: {ULH: {scale: 0.85, positive_only: true}, LLH: {scale: 0.85, positive_only: true}, JAW: {scale: 0.85},
                 UP: {scale: 0.85}, LP: {scale: 0.85}}
        finding: "reduced amplitude overall, hypo-articulation (docs/sources.md#padova-emotions)"
      - id: sadness.corners
        params: {LW: {add: -0.2}, CR: {add: -0.5}}
        finding: "corners lowered (AU15), LW slightly reduced (docs/sources.md#padova-emotions)"

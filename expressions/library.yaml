# yaml-language-server: $schema=../schemas/library.schema.json
# The expression library (paper §5): meaning -> facial expression (action units with FACS weights, or
# direct FAPs), with onset/offset defaults (§3) and display thresholds (§4). Action lists copied from
# Greta's facelibrary.xml (isir/greta, LGPL-3.0/GPL-3.0); timing defaults are proposed values within
# the published ranges of docs/sources.md#expression-timing (no per-emotion millisecond values are published).
provenance:
  kind: published
  source: "Greta facelibrary.xml (isir/greta bin/BehaviorRealizer/BehaviorLexicon/, commit 48345c53): actions and intensities; timing and thresholds: docs/sources.md#partial-displays"
  notes: "onset/offset/thresholds are proposed defaults [docs/sources.md#expression-timing: no millisecond values per emotion are published]"
default_onset: 0.2
default_offset: 0.3
expressions:
  joy:
    actions: {AU6: 1, AU12: 1}
    onset: 0.2
    offset: 0.75
    thresholds: {AU6: 0.5}
    emotion: joy
    source: "Greta facelibrary.xml 'joy'; onset: paper §3 'expressions of joy appear very rapidly; this is characterized by a short onset time', so one step above the library's fastest (surprise 0.15 s: Pelachaud, Badler & Steedman 1996, docs/sources.md#expression-timing) and below anger's and fear's (derived by that ordering; docs/sources.md#expression-timing's proposed 300-500 ms is not followed, the paper says short); offset 500-1000 ms (docs/sources.md#expression-timing: happiness's offset longer than its onset); a slight smile shows in the lower face only (docs/sources.md#partial-displays)"
  sadness:
    actions: {AU1: 1, AU4: 1, AU15: 1, AU54: 0.2, AU64: 0.35}
    onset: 0.75
    offset: 1.5
    thresholds: {AU15: 0.5, AU54: 0.5, AU64: 0.5}
    emotion: sadness
    source: "Greta facelibrary.xml 'sadness' (AU1, AU4, AU15); slow onset, long offset (paper §3; docs/sources.md#expression-timing); low-intensity sadness shows in the brows alone (docs/sources.md#partial-displays); the head and the gaze lowered (AU54 0.2 = 4 degrees, AU64 0.35 = 8 degrees: docs/sources.md#greta-gaze)"
  anger:
    actions: {AU4: 0.8, AU5: 0.3, AU7: 0.3, AU23: 1}
    onset: 0.4
    offset: 0.5
    thresholds: {AU23: 0.5}
    emotion: anger
    source: "Greta facelibrary.xml 'anger'; onset 300-500 ms (docs/sources.md#expression-timing); pressed lips alone are ambiguous (docs/sources.md#partial-displays)"
  fear:
    actions: {AU1: 1, AU2: 1, AU4: 1, AU5: 1, AU20: 0.3, AU26: 1}
    onset: 0.25
    offset: 0.5
    thresholds: {brows: 0.7, eyes: 0.7}
    emotion: fear
    source: "Greta facelibrary.xml 'fear'; onset 200-300 ms; paper §4: mild fear shows only around the mouth, extreme fear eyes and mouth"
  surprise:
    actions: {AU1: 1, AU2: 1, AU5: 1, AU26: 1}
    onset: 0.15
    offset: 0.5
    thresholds: {AU26: 0.5}
    emotion: surprise
    source: "Greta facelibrary.xml 'surprise'; onset 100-200 ms, offset 500 ms (docs/sources.md#expression-timing); brows+eyes only = questioning (docs/sources.md#partial-displays)"
  disgust:
    actions: {AU6: 0.6, AU15: 1, AU16: 1}
    onset: 0.35
    offset: 0.5
    thresholds: {AU6: 0.5}
    emotion: disgust
    source: "Greta facelibrary.xml 'disgust'; onset 300-400 ms; disgust can appear in the mouth alone (docs/sources.md#expression-timing)"
    comment: "AU9 dropped: aulibrary.xml declares no FAPs for it"
  relief:
    actions: {AU43: 0.25, AU25: 0.3, AU26: 0.25, AU12: 0.4}
    source: "Greta facelibrary.xml 'relief'"
  sorry-for:
    actions: {AU1: 0.5}
    source: "Greta facelibrary.xml 'sorry-for'"
  happy-for:
    actions: {AU6: 0.36, AU12: 0.38}
    emotion: mild-joy
    source: "Greta facelibrary.xml 'happy-for'"
  gloating:
    actions: {AU7: 0.15, AU12: 0.59}
    source: "Greta facelibrary.xml 'gloating'"
  hate:
    actions: {AU4: 1, AU5: 0.6, AU7: 0.6, AU15: 0.6}
    emotion: anger
    source: "Greta facelibrary.xml 'hate'"
  envy:
    actions: {AU7: 0.33, AU15: 0.15, AU20: 0.28}
    source: "Greta facelibrary.xml 'envy'"
  embarrassment:
    actions: {AU18: 1, AU39: 0.6}
    source: "Greta facelibrary.xml 'embarrassment'"
  disappointment:
    actions: {AU15: 0.6, AU2: 0.3}
    emotion: mild-sadness
    source: "Greta facelibrary.xml 'disappointment'"
  pride:
    actions: {AU6: 0.8, AU12: 0.43}
    source: "Greta facelibrary.xml 'Pride'"
  liking:
    actions: {AU12: 0.8}
    source: "Greta facelibrary.xml 'Liking'"
  disliking:
    actions: {AU4: 0.3, AU5: 0.5, AU7: 0.5, AU23: 0.5}
    source: "Greta facelibrary.xml 'Disliking'"
  despair:
    actions: {AU1: 0.5, AU4: 0.5, AU15: 0.5}
    emotion: sadness
    source: "Greta facelibrary.xml 'despair'"
  greet:
    actions: {AU6: 0.8, AU12: 0.4}
    source: "Greta facelibrary.xml 'greet'"
  suggest:
    actions: {AU2: 0.6, AU55: 0.6}
    source: "Greta facelibrary.xml 'suggest'"
  agree:
    actions: {AU5: 0.6}
    source: "Greta facelibrary.xml 'agree'"
  disagree:
    actions: {AU4: 0.56}
    source: "Greta facelibrary.xml 'disagree'"
  propose:
    actions: {AU2: 0.6}
    source: "Greta facelibrary.xml 'propose'"
  praise:
    actions: {AU1: 0.3, AU12: 0.41}
    source: "Greta facelibrary.xml 'praise'"
  warn:
    actions: {AU4: 0.5, AU55: 0.5}
    source: "Greta facelibrary.xml 'warn'"
  incite:
    actions: {AU12: 0.59, AU35: 0.43}
    source: "Greta facelibrary.xml 'incite'"
  certain:
    actions: {AU2: 0.8}
    source: "Greta facelibrary.xml 'certain'"
  uncertain:
    actions: {AU1: 0.5, AU12: 0.2, AU6: 0.2, AU17: 0.4, AU20: 0.7}
    source: "Greta facelibrary.xml 'uncertain'"
  emphasis:
    actions: {AU1: 0.3, AU2: 0.3}
    onset: 0.1
    offset: 0.15
    source: "Greta facelibrary.xml 'Hstar'; Greta expression Hstar (pitch accent); short onset/offset proposed"
  question:
    actions: {AU1: 0.4, AU2: 0.4}
    source: "proposed: raised brows mark a question (Ekman & Friesen: brows+eyes = 'questioning', docs/sources.md#partial-displays); no Greta entry"
  # -- signals of the remaining APML functions (expressions/apml.yaml) ------------------------------
  raise_brows:
    actions: {AU1: 1, AU2: 1}
    source: "Greta facelibrary.xml 'raise_brows'; the adversative (contrast) signal of Poggi & Pelachaud 2000"
  eyebrows_raise:
    actions: {AU2: 0.8}
    source: "Greta facelibrary.xml 'Eyebrows_Raise'; the light brow raise proposed for belief-relation gen-spec (expressions/apml.yaml)"
  frown:
    actions: {AU4: 0.8}
    source: "Greta facelibrary.xml 'Eyebrows_Frown'; the anger core Poggi & Pelachaud 2000 find in ordering"
  worry:
    actions: {AU1: 0.6, AU4: 0.6, AU15: 0.6}
    source: "Greta facelibrary.xml 'worry'; the sadness/worry core Poggi & Pelachaud 2000 find in imploring"
  narrow_eyes:
    actions: {AU7: 0.6}
    source: "proposed: Greta aulibrary.xml AU7 (lid tightener) at 0.6, for adjectival small/tiny/subtle (no Greta entry)"
  wide_eyes:
    actions: {AU5: 1}
    source: "Greta facelibrary.xml 'Eyes_Big_Open'"
  eyes_closed:
    actions: {AU43: 1}
    source: "Greta facelibrary.xml gaze 'eyes_closed'; blinks never fall inside it (expressions/styles/)"
  # -- behaviours (expressions/styles/): a blink, the gaze directions, a head nod --------------------
  blink:
    actions: {AU43: 1}
    onset: 0.09
    offset: 0.15
    source: "Greta aulibrary.xml AU43 (eyes closed) over a blink's time; the style draws each blink's closing, closed and opening times"
  look_left:
    actions: {AU61: 1}
    source: "Greta facelibrary.xml gaze 'look_left'; a style's gaze amount scales it"
  look_right:
    actions: {AU62: 1}
    source: "Greta facelibrary.xml gaze 'look_right'"
  look_up:
    actions: {AU63: 1}
    source: "Greta facelibrary.xml gaze 'look_up'"
  look_down:
    actions: {AU64: 0.5, AU43: 0.2}
    source: "Greta facelibrary.xml gaze 'look_down': the upper lids follow the eyes down (AU43 0.2)"
  look_up_left:
    actions: {AU63: 1, AU61: 1}
    source: "Greta facelibrary.xml gaze 'look_up_left'"
  look_up_right:
    actions: {AU63: 1, AU62: 1}
    source: "Greta facelibrary.xml gaze 'look_up_right'"
  look_down_left:
    actions: {AU64: 1, AU61: 1}
    source: "Greta facelibrary.xml gaze 'look_down_left'"
  look_down_right:
    actions: {AU64: 1, AU62: 1}
    source: "Greta facelibrary.xml gaze 'look_down_right'"
  head_up:
    actions: {AU53: 1}
    source: "Greta aulibrary.xml AU53 (head up, 0.25 rad at 1); a style's head movement amount scales it"
  head_turn_left:
    actions: {AU51: 1}
    source: "Greta aulibrary.xml AU51 (head turned to the face's left, 0.6 rad at 1)"
  head_turn_right:
    actions: {AU52: 1}
    source: "Greta aulibrary.xml AU52 (head turned to the face's right, 0.6 rad at 1)"
  head_nod:
    actions: {AU54: 1}
    onset: 0.12
    offset: 0.2
    source: "Greta aulibrary.xml AU54 (head down, 0.36 rad at 1); a style's nod amount scales it"

# yaml-language-server: $schema=../../schemas/style.schema.json
# The default agent: how it blinks, looks and moves its head while it speaks (paper §5: gaze has its own
# expressivity, "length of mutual gaze, ratio of gaze aversion and looking at"). Every behaviour is an
# expression of the library placed by these numbers; `moue animate --style NAME` picks another file of
# this folder, `--seed N` another draw of the random parts (the same seed gives the same animation).
provenance:
  kind: published
  source: "blink rate: Bentivoglio et al. 1997 (Movement Disorders 12:1028-34); blink phases: Stern, Walrath & Goldstein 1984 (Psychophysiology 21:22-33), Sforza et al. 2008 (Ophthalmic Physiol Opt 28:345-53); gaze: Argyle & Cook 1976 (Gaze and Mutual Gaze), Kendon 1967; per-parameter notes under `sources`"
  notes: "Published: the conversational blink rate, the blink phase durations, the speaker's share of gaze at the listener and the mean gaze length. Proposed (to calibrate): event probabilities, gaze directions and amplitude, nod and idle-motion amplitudes."
description: "a speaker in face-to-face conversation, with the published averages"
blink:
  expression: blink
  rate: {mean: 20, min: 15, max: 35}
  spread: 0.5
  min_interval: 1.0
  closing: {min: 0.06, max: 0.10}
  closed: {min: 0.02, max: 0.06}
  opening: {min: 0.10, max: 0.18}
  on: {accent: 0.3, boundary: 0.5, pause: 0.5}
  suppress_above: 0.5
gaze:
  mutual_gaze: 2.95
  aversion_ratio: 0.59
  spread: 0.6
  min_look: 0.4
  directions: {look_left: 0.25, look_right: 0.25, look_down_left: 0.15, look_down_right: 0.15, look_down: 0.1,
               look_up_left: 0.05, look_up_right: 0.05}
  amount: {min: 0.15, max: 0.55}
  shift: 0.04
  eye_speed: 150
  head: {beyond: 15, speed: 50, lag: 0.05}
  on:
    turn-take: {look: away, for: 1.5}
    turn-give: {look: at, for: 2.0}
    theme: {look: away, for: 1.0, p: 0.4}
    rheme: {look: at, for: 1.5, p: 0.4}
head:
  nod: {expression: head_nod, amount: 0.08, onset: 0.12, apex: 0.04, offset: 0.2, on: {accent: 0.6}}
  moves:
    tone_low: {expressions: {head_nod: 1}, amount: 0.1, onset: 0.2, apex: 0.15, offset: 0.45, on: {boundary-low: 0.8}}
    tone_high: {expressions: {head_up: 1}, amount: 0.14, onset: 0.2, apex: 0.15, offset: 0.45, on: {boundary-high: 0.8}}
    aside: {expressions: {head_turn_left: 1, head_turn_right: 1}, amount: 0.06, onset: 0.15, apex: 0.05, offset: 0.3,
            on: {accent: 0.25}}
  idle:
    amplitude: {head_pitch: 1200, head_yaw: 1500, head_roll: 800}
    period: {min: 2.0, max: 6.0}
    components: 3
    fade: 0.5
sources:
  blink.rate: "Bentivoglio et al. 1997, 150 subjects: 17 blinks/min at rest, 26 in conversation, 4.5 reading. The periodic blinks aim at 20/min; the accent, boundary and pause blinks bring a speaking agent near 26. The declared range 15-35 is proposed around those means."
  blink.spread: "proposed: log-normal intervals (Bentivoglio et al. fit a log-normal to blink rates across subjects; the interval shape is assumed)"
  blink.phases: "Stern et al. 1984: about 100 ms from the start of the lid's fall to full closure, a closed phase of at most 300 ms (endogenous blinks); Sforza et al. 2008: closing 40-47 % faster than opening, so opening = closing x 1.4-1.9 (derived: 0.06-0.10 s closing gives 0.10-0.18 s opening); the closed phase of a spontaneous blink is proposed short (20-60 ms)"
  blink.on: "Pelachaud, Badler & Steedman 1996 (Cognitive Science 20:1-46): blinks fall on accents and at the ends of phrases besides the periodic ones; Condon & Ogston 1971: blinks synchronised with speech units. Probabilities proposed."
  gaze: "Argyle & Cook 1976: a speaker looks at the listener about 41 % of the time (aversion ratio 0.59), the mean gaze lasts about 2.95 s; Kendon 1967: speakers look away as they begin and at the listener as they finish (turn-take, turn-give); Cassell, Torres & Prevost 1999: looking away at the start of themes, at the listener at the start of rhemes (probabilities proposed: 0.4, because at higher chances the theme and rheme turns, one each per short sentence, outweigh the declared ratio; python bench/behaviour.py measures the share of time away against it)"
  gaze.directions: "proposed: sideways and down more than up; Greta's look_* expressions (facelibrary.xml)"
  gaze.amount: "proposed: 0.15-0.55 of Greta's full eyeball turn (AU61-64: 0.6 rad yaw, 0.4 rad pitch) = 5-19 degrees sideways, drawn per look (0.25, 9 degrees, was the mean before issue 35), so that some looks are wide enough for the head to join"
  gaze.shift: "proposed: the shortest gaze shift, 40 ms (a saccade of about 10 degrees lasts 40-60 ms)"
  gaze.eye_speed: "Greta's gaze realizer (docs/sources.md#greta-gaze): the eyes turn at about 150 degrees/s, a 9-degree shift in 60 ms"
  gaze.head: "Greta's gaze realizer (docs/sources.md#greta-gaze): the head joins shifts beyond about 15 degrees, at about 50 degrees/s, starting about 50 ms after the eyes; human eye-head coordination has the same order (Stahl 1999, Exp Brain Res 126:41-54: head movements join saccades beyond an eye-only range of about 15-20 degrees; Zangemeister & Stark 1982, Exp Neurol 77:563-577: the head starts tens of ms after the eyes)"
  head.moves.tone: "Graf et al. 2002 (FG 2002, 'Visual prosody'): head movements mark phrase boundaries; the direction follows the boundary tone (proposed, as in Greta's realizer, docs/sources.md#greta-gaze: down at a low tone, up at a high one); amounts proposed: 0.1 of AU54 = 2 degrees down, 0.14 of AU53 = 2 degrees up"
  head.moves.aside: "Hadar et al. 1983 (Language and Speech 26:117-129): the head moves on stressed syllables, turns as well as nods; probability and amount proposed: 0.25 of the accents, 0.06 of AU51/AU52 = 2 degrees"
  head.nod: "Hadar et al. 1983 (Language and Speech 26:117-129): head movements accompany stressed syllables; Graf et al. 2002 (FG 2002, 'Visual prosody'): nods with pitch accents; amplitude proposed: 0.08 of Greta's AU54 (0.36 rad) = 1.7 degrees"
  head.idle: "proposed: below one degree per axis, periods of 2-6 s (the head is never still while speaking: Graf et al. 2002)"

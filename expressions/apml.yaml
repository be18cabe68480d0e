# yaml-language-server: $schema=../schemas/apml.schema.json
# Which APML tag and attribute value selects which meaning of the expression library (paper §5:
# "the Greta engine looks up in a library of expression to instantiate this meaning"), which behaviour
# event it raises (the agent's style, expressions/styles/, says what blinks, gaze and head do at it),
# and which functions deliberately show nothing (no_signal, with the reason). `moue validate` lists
# every function of the accepted dialects left out of all three (W107).
provenance:
  kind: published
  source: "APML (De Carolis, Pelachaud, Poggi & Steedman 2004; docs/sources.md#apml: Festival's and the Italian IFD dialects; Greta's open affect names); meanings named as in Greta facelibrary.xml; per-function sources on each entry's comment"
  notes: "Mappings marked 'proposed' choose a Greta library expression where no stored source gives the signal of that function; they are defaults to be checked by a linguist."
meanings:
  - {tag: theme, attribute: affect}            # affect="anger": the value names the meaning
  - {tag: rheme, attribute: affect}
  - {tag: performative, attribute: affect}
  - {tag: emphasis, attribute: affect}
  - {tag: affective, attribute: type}
  # Performatives: Greta facelibrary.xml has greet, suggest, agree, disagree, propose, praise, warn,
  # incite, certain. The others follow Poggi & Pelachaud (2000, "Performative facial expressions in
  # animated faces"), whose analysis finds the expressions of sadness/worry in imploring and begging,
  # of anger (frown) in ordering and criticising, of happiness in approving and praising, of surprise
  # (raised brows) in asking: each is mapped to the Greta expression of that emotion's core, proposed.
  # inform, paraphrase, announce, recognize, request: no signal of their own (neutral informing).
  - tag: performative
    attribute: type
    values: {greet: greet, suggest: suggest, agree: agree, propose: propose, praise: praise, warn: warn,
             incite: incite, disagree: disagree, question: question, ask: question, inform: null,
             paraphrase: null, implore: worry, order: frown, approve: agree, recognize: null,
             criticize: disagree, accept: agree, advice: suggest, confirm: certain, refuse: disagree,
             request: null, announce: null, beg: worry}
  - {tag: performative, attribute: certainty, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  - {tag: theme, attribute: certainty, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  - {tag: rheme, attribute: certainty, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  - {tag: certainty, attribute: type, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  # Belief relations (paper §5's example: <theme belief-relation="gen-spec" affect="anger">). No stored
  # source gives a per-relation signal; raised brows are the shared core Poggi & Pelachaud (2000) find in
  # emphasis and in adversative signals, so contrast (adversative) shows them fully and gen-spec (a general
  # statement followed by its specification) lightly (eyebrows_raise, Greta's AU2 0.8), proposed. cause-effect,
  # solutionhood, suggestion, modifier, justification: no agreed signal (no_signal below).
  - tag: theme
    attribute: belief-relation
    values: {gen-spec: eyebrows_raise, contrast: raise_brows, cause-effect: null, solutionhood: null,
             suggestion: null, modifier: null, justification: null}
  - tag: rheme
    attribute: belief-relation
    values: {gen-spec: eyebrows_raise, contrast: raise_brows, cause-effect: null, solutionhood: null,
             suggestion: null, modifier: null, justification: null}
  - tag: belief-relation
    attribute: type
    values: {gen-spec: eyebrows_raise, contrast: raise_brows, cause-effect: null, solutionhood: null,
             suggestion: null, modifier: null, justification: null}
  # Meta-cognitive functions: thinking and remembering look up and aside, planning looks aside (Poggi,
  # Pelachaud & de Rosis 2000, "Eye communication in a conversational 3D synthetic agent": gaze signals
  # of meta-cognitive states); Greta's gaze expressions look_up_left and look_left.
  - {tag: meta-cognitive, attribute: type, values: {thinking: look_up_left, remember: look_up_left, planning: look_left}}
  # Emphasis: Greta's pitch-accent expression Hstar (raised brows); its head nod and blink are events (below).
  - {tag: emphasis, meaning: emphasis}
  # Adjectival emphasis (Festival's DTD: small|tiny; the IFD dialect's <adjectival type>): narrowed eyes
  # for small things, widened eyes for big ones (iconic eye signals, proposed: Greta's lid tightener
  # AU7 and its Eyes_Big_Open AU5); difficult: a frown.
  - tag: emphasis
    attribute: adjectival
    values: {small: narrow_eyes, tiny: narrow_eyes, subtle: narrow_eyes, difficult: frown, big: wide_eyes,
             long: wide_eyes, large: wide_eyes, great: wide_eyes}
  - tag: adjectival
    attribute: type
    values: {small: narrow_eyes, tiny: narrow_eyes, subtle: narrow_eyes, difficult: frown, big: wide_eyes,
             long: wide_eyes, large: wide_eyes, great: wide_eyes}
events:
  # Turn allocation drives gaze (Kendon 1967: speakers look away as they take the turn and at the
  # listener as they end it; the "mutual-break" pattern of Novick et al. 1996); Festival's and IFD's names.
  - {tag: turnallocation, attribute: type, values: {take: turn-take}, at: start}
  - {tag: turnallocation, attribute: type, values: {give: turn-give}, at: end}
  - {tag: turn-allocation, attribute: type, values: {taketurn: turn-take}, at: start}
  - {tag: turn-allocation, attribute: type, values: {giveturn: turn-give}, at: end}
  # Theme and rheme: looking away at the start of a theme, at the listener at the start of a rheme
  # (Cassell, Torres & Prevost 1999, "Turn taking vs. discourse structure").
  - {tag: theme, event: theme, at: start}
  - {tag: rheme, event: rheme, at: start}
  # The pitch accent of an emphasis: a head nod and a blink may land on it (Hadar et al. 1983: head
  # movements at stressed syllables; Pelachaud, Badler & Steedman 1996: blinks on accents).
  - {tag: emphasis, event: accent, at: accent}
  # Phrase boundaries: blinks at the end of phrases and at pauses (Pelachaud, Badler & Steedman 1996;
  # Condon & Ogston 1971: blinks synchronised with the speech's units).
  - {tag: boundary, event: boundary, at: start}
  - {tag: pause, event: boundary, at: start}
  # The boundary tone moves the head with the pitch: down at a low tone, up at a high one (the APML DTD's
  # boundary types; docs/sources.md#greta-gaze). The final tone is the second letter of LL, HL, LH, HH.
  - {tag: boundary, attribute: type, values: {L: boundary-low, LL: boundary-low, HL: boundary-low, H: boundary-high,
                                              HH: boundary-high, LH: boundary-high}, at: start}
no_signal:
  - {tag: belief-relation, attribute: type, values: [cause-effect, solutionhood, suggestion, modifier, justification],
     why: "no facial signal of these relations in Greta's library or the APML papers stored here; their tags still time the text"}
  - {tag: topic-comment, why: "the IFD dialect's information structure; no signal of its own in Greta's library (theme/rheme carry gaze)"}
  - {tag: deictic, why: "pointing needs the scene's object positions, which moue does not model"}
  - {tag: emphasis, attribute: deictic, why: "pointing needs the scene's object positions, which moue does not model"}

# yaml-language-server: $schema=../../schemas/speech.schema.json
# The built-in Czech text -> timed phonemes model: ordered letter-to-phone rewrite rules (first match
# wins), the letter names of acronyms, and Festival's Czech phone durations. Output symbols are those
# of Festival's Czech voice (voice_czech_ph), so it is interchangeable with `--speech festival`.
# Agreement with that voice, word by word (python bench/speech_agreement.py --lang cs --frequent A:B):
# see docs/new-language.md, "A worked example: Czech".
provenance:
  kind: published
  source: "standard Czech orthography and its regular pronunciation (Palková, Fonetika a fonologie češtiny, 1994), written as rules here; where a rule follows festival-czech 0.3 czech.scm (Brailcom, GPL-2+: its czech-orthography rules and czech-adjust-segments voicing assimilation) it says so; durations: czech.scm czech-phoneme-durations (the model of voice_czech_ph); pauses: observed from voice_czech_ph on 20 sentences (docs/new-language.md, worked example)"
  rule: "checked against Festival's Czech (voice_czech_ph) word by word: tests/words.tsv (moue test), and the wordfreq ranks of bench/speech_agreement.py --lang cs (2026-12-17: ranks 1-3000 read for errors, then 3001-6000 99.4 % and 6001-9000 99.5 % identical strings, the latter after one fix)"
  notes: "the orthography facts are the standard description (as in Palková 1994), not re-checked against that book here. Not modelled (Festival does them across words): voicing assimilation to the next word's first consonant (s bratrem: z b), and the glottal stroke _ before a vowel-initial word (na _okně)"
alphabet: "aábcčdďeéěfghiíjklmnňoópqrřsštťuúůvwxyýzž'"
transliterate: {ä: e, ö: e, ü: y, ß: s}        # as czech.scm's czech-normalize reads foreign letters
letter_classes:
  V: [a, á, e, é, ě, i, í, o, ó, u, ú, ů, y, ý]
  C: [b, c, č, d, ď, f, g, h, j, k, l, m, n, ň, p, q, r, ř, s, š, t, ť, v, w, x, z, ž]
  # ě, i, í after d t n make them palatal (ď ť ň); after b p v f ě is j e, after m it is ň e
  PALATALISING: [ě, i, í]
  LABIAL: [b, p, v, f]
  VELAR: [k, g]
  # obstruents by voicing (letters; ch begins with c); v and ř do not voice what comes before them
  UNVOICED: [p, t, ť, k, s, š, c, č, f, q, x]
  VOICING: [b, d, ď, g, z, ž, h]
  SZ: [s, z]
  ZZ: [z, ž]
  # what makes a syllable: the vowels, and r l between consonants (krk, vlk, prst: words, not acronyms)
  SYLLABIC: [a, á, e, é, ě, i, í, o, ó, u, ú, ů, y, ý, r, l]
glides: {}
final_hiatus: false
rules:
  # two letters, one phone
  - {id: cs.g2p.ch_before_final, in: ch, out: ch, after: [VOICING, "#"]}
  - {id: cs.g2p.ch_voiced, in: ch, out: h, after: [VOICING]}
  - {id: cs.g2p.ch, in: ch, out: ch}
  - {id: cs.g2p.dzh_final, in: dž, out: "c~", after: ["#"]}
  - {id: cs.g2p.dzh, in: dž, out: "dz~"}
  - {id: cs.g2p.dz, in: dz, out: dz}
  # ě (czech.scm: DTN ě = e, BPV ě = j e, m ě = n~ e)
  - {id: cs.g2p.me, in: mě, out: "m n~ e"}
  - {id: cs.g2p.e_caron_dtn, in: ě, out: e, before: [d]}
  - {id: cs.g2p.e_caron_t, in: ě, out: e, before: [t]}
  - {id: cs.g2p.e_caron_n, in: ě, out: e, before: [n]}
  - {id: cs.g2p.e_caron, in: ě, out: j e}
  # d t n before ě i í are palatal, except in loans; the loan endings and prefixes that keep them hard
  # (czech.scm's special rules: -ismus -ista -istický -tický -tiv- anti- techni- disp-)
  - {id: cs.g2p.d_ism, in: d, out: d, after: [i, SZ, m]}
  - {id: cs.g2p.n_ism, in: n, out: n, after: [i, SZ, m]}
  - {id: cs.g2p.t_ism, in: t, out: t, after: [i, SZ, m]}
  - {id: cs.g2p.n_ist, in: n, out: n, after: [i, s, t]}
  - {id: cs.g2p.t_ist, in: t, out: t, after: [i, s, t]}
  - {id: cs.g2p.t_ick, in: t, out: t, after: [i, c, k]}
  - {id: cs.g2p.t_iv, in: t, out: t, after: [i, v]}
  - {id: cs.g2p.t_anti, in: t, out: t, before: ["#", a, n], after: [i]}
  - {id: cs.g2p.n_techni, in: n, out: n, before: [t, e, c, h], after: [i]}
  - {id: cs.g2p.d_isp, in: d, out: d, after: [i, s, p]}
  # native words: palatal (give a loan that is not covered a lexicon entry)
  - {id: cs.g2p.d_pal, in: d, out: "d~", after: [PALATALISING]}
  - {id: cs.g2p.t_pal, in: t, out: "t~", after: [PALATALISING]}
  - {id: cs.g2p.n_pal, in: n, out: "n~", after: [PALATALISING]}
  # n before k g is velar (czech.scm: n -> n* before a postnasal phone)
  - {id: cs.g2p.n_velar, in: n, out: "n*", after: [VELAR]}
  # ř: voiceless after a voiceless consonant and before a voiceless one or the word's end
  - {id: cs.g2p.r_caron_after_unvoiced, in: ř, out: "r~*", before: [UNVOICED]}
  - {id: cs.g2p.r_caron_final, in: ř, out: "r~*", after: ["#"]}
  - {id: cs.g2p.r_caron_unvoiced, in: ř, out: "r~*", after: [UNVOICED]}
  - {id: cs.g2p.r_caron, in: ř, out: "r~"}
  # a voiced obstruent before a voiceless one or the word's end becomes its voiceless partner
  # (czech.scm czech-adjust-segments, within the word; at the end of a word as before a pause)
  - {id: cs.g2p.b_devoiced, in: b, out: p, after: [UNVOICED]}
  - {id: cs.g2p.b_final, in: b, out: p, after: ["#"]}
  - {id: cs.g2p.d_devoiced, in: d, out: t, after: [UNVOICED]}
  - {id: cs.g2p.d_final, in: d, out: t, after: ["#"]}
  - {id: cs.g2p.d_caron_devoiced, in: ď, out: "t~", after: [UNVOICED]}
  - {id: cs.g2p.d_caron_final, in: ď, out: "t~", after: ["#"]}
  - {id: cs.g2p.g_devoiced, in: g, out: k, after: [UNVOICED]}
  - {id: cs.g2p.g_final, in: g, out: k, after: ["#"]}
  - {id: cs.g2p.z_devoiced, in: z, out: s, after: [UNVOICED]}
  - {id: cs.g2p.z_final, in: z, out: s, after: ["#"]}
  - {id: cs.g2p.z_cluster_final, in: z, out: s, after: [d, "#"]}       # hvězd: s t (czech.scm repeats its pass)
  - {id: cs.g2p.zh_devoiced, in: ž, out: "s~", after: [UNVOICED]}
  - {id: cs.g2p.zh_final, in: ž, out: "s~", after: ["#"]}
  - {id: cs.g2p.v_devoiced, in: v, out: f, after: [UNVOICED]}
  - {id: cs.g2p.v_cluster, in: v, out: f, after: [ZZ, UNVOICED]}         # vztah: f s t (czech.scm repeats its pass)
  - {id: cs.g2p.v_final, in: v, out: f, after: ["#"]}
  - {id: cs.g2p.h_devoiced, in: h, out: ch, after: [UNVOICED]}
  - {id: cs.g2p.h_final, in: h, out: ch, after: ["#"]}
  # a voiceless obstruent before a voiced one (not v, not ř) becomes its voiced partner (kde: g d e)
  - {id: cs.g2p.k_voiced, in: k, out: g, after: [VOICING]}
  - {id: cs.g2p.t_voiced, in: t, out: d, after: [VOICING]}
  - {id: cs.g2p.t_caron_voiced, in: ť, out: "d~", after: [VOICING]}
  - {id: cs.g2p.p_voiced, in: p, out: b, after: [VOICING]}
  - {id: cs.g2p.s_voiced, in: s, out: z, after: [VOICING]}
  - {id: cs.g2p.sh_voiced, in: š, out: "z~", after: [VOICING]}
  - {id: cs.g2p.c_voiced, in: c, out: dz, after: [VOICING]}
  - {id: cs.g2p.ch_caron_voiced, in: č, out: "dz~", after: [VOICING]}
  - {id: cs.g2p.f_voiced, in: f, out: v, after: [VOICING]}
  # i y next to vowels (czech.scm's `i' handling, in its order): the word i alone is a vowel; between
  # vowels (or a vowel and the word's edge) a glide (you: j o u; historii: ... i j j); before a vowel
  # i j (Marie, studie); after a vowel a glide (medaili: m e d a j l i)
  - {id: cs.g2p.i_alone, in: i, out: i, before: ["#"], after: ["#"]}
  - {id: cs.g2p.i_between, in: i, out: j, before: [V], after: [V]}
  - {id: cs.g2p.y_between, in: y, out: j, before: [V], after: [V]}
  - {id: cs.g2p.i_initial, in: i, out: j, before: ["#"], after: [V]}
  - {id: cs.g2p.y_initial, in: y, out: j, before: ["#"], after: [V]}
  - {id: cs.g2p.i_final, in: i, out: j, before: [V], after: ["#"]}
  - {id: cs.g2p.y_final, in: y, out: j, before: [V], after: ["#"]}
  - {id: cs.g2p.i_long_between, in: í, out: "j i: j", before: [V], after: [V]}
  - {id: cs.g2p.i_hiatus, in: i, out: i j, after: [V]}
  - {id: cs.g2p.y_hiatus, in: y, out: i j, after: [V]}
  - {id: cs.g2p.i_long_hiatus, in: í, out: "i: j", after: [V]}
  - {id: cs.g2p.i_after_vowel, in: i, out: j, before: [V]}
  - {id: cs.g2p.y_after_vowel, in: y, out: j, before: [V]}
  - {id: cs.g2p.i_long_after_vowel, in: í, out: "j i:", before: [V]}
  # long vowels (the acute and the ring: ů is long u)
  - {id: cs.g2p.a_long, in: á, out: "a:"}
  - {id: cs.g2p.e_long, in: é, out: "e:"}
  - {id: cs.g2p.i_long, in: í, out: "i:"}
  - {id: cs.g2p.y_long, in: ý, out: "i:"}
  - {id: cs.g2p.o_long, in: ó, out: "o:"}
  - {id: cs.g2p.u_long, in: ú, out: "u:"}
  - {id: cs.g2p.u_ring, in: ů, out: "u:"}
  # one letter, one phone
  - {id: cs.g2p.y, in: y, out: i}
  - {id: cs.g2p.c_caron, in: č, out: "c~"}
  - {id: cs.g2p.d_caron, in: ď, out: "d~"}
  - {id: cs.g2p.n_caron, in: ň, out: "n~"}
  - {id: cs.g2p.s_caron, in: š, out: "s~"}
  - {id: cs.g2p.t_caron, in: ť, out: "t~"}
  - {id: cs.g2p.z_caron, in: ž, out: "z~"}
  - {id: cs.g2p.q, in: q, out: k v}
  - {id: cs.g2p.w, in: w, out: v}
  - {id: cs.g2p.x, in: x, out: k s}
  - {id: cs.g2p.a, in: a, out: a}
  - {id: cs.g2p.b, in: b, out: b}
  - {id: cs.g2p.c, in: c, out: c}
  - {id: cs.g2p.d, in: d, out: d}
  - {id: cs.g2p.e, in: e, out: e}
  - {id: cs.g2p.f, in: f, out: f}
  - {id: cs.g2p.g, in: g, out: g}
  - {id: cs.g2p.h, in: h, out: h}
  - {id: cs.g2p.i, in: i, out: i}
  - {id: cs.g2p.j, in: j, out: j}
  - {id: cs.g2p.k, in: k, out: k}
  - {id: cs.g2p.l, in: l, out: l}
  - {id: cs.g2p.m, in: m, out: m}
  - {id: cs.g2p.n, in: n, out: n}
  - {id: cs.g2p.o, in: o, out: o}
  - {id: cs.g2p.p, in: p, out: p}
  - {id: cs.g2p.r, in: r, out: r}
  - {id: cs.g2p.s, in: s, out: s}
  - {id: cs.g2p.t, in: t, out: t}
  - {id: cs.g2p.u, in: u, out: u}
  - {id: cs.g2p.v, in: v, out: v}
  - {id: cs.g2p.z, in: z, out: z}
# Czech stress is on the first syllable and does not change vowel quality; the phone set has no
# stress mark, so it is not written.
stress:
  default: initial
  monosyllables: true
  quality: []
  positions: []
  accented_endings: []
lexicon: {}
spellings: {}
derivations: []
inflection: {}
suffixes: []
apocope: {}
prefixes: []
prefix_alike: []
# A word with no letter that can make a syllable (an acronym: dph, bbc; not krk, vlk) is read as its letters' names (czech.scm reads
# them so too; it also puts a glottal stroke _ before a name that starts with a vowel, not modelled).
letter_names:
  without: SYLLABIC
  names: {b: "b e:", c: "c e:", č: "c~ e:", d: "d e:", ď: "d~ e:", f: "e f", g: "g e:", h: "h a:",
          j: "j e:", k: "k a:", l: "e l", m: "e m", n: "e n", ň: "e n~", p: "p e:", q: "k v e:", r: "e r",
          ř: "e r~", s: "e s", š: "e s~", t: "t e:", ť: "t~ e:", v: "v e:", w: "d v o j i t e: v e:",
          x: "i k s", z: "z e t", ž: "z~ e t"}
  min_letters: 2
  source: "the Czech names of the letters (Palková 1994); as voice_czech_ph says them"
durations:
  source: "inherent = czech.scm czech-phoneme-durations (s x 1000), which voice_czech_ph scales by a stress-unit factor of 0.90-1.03 (not modelled); no compression factors; pauses as voice_czech_ph inserts them, observed on 20 sentences: 100 ms initial, 84-93 ms at a comma, 211-234 ms at a full stop and at the end"
  inherent: {"a": 98, "a:": 142, "e": 99, "e:": 126, "i": 77, "i:": 120, "o": 89, "o:": 137, "u": 82, "u:": 139,
             "b": 67, "c": 102, "ch": 87, "c~": 99, "d": 62, "dz": 108, "dz~": 94, "d~": 77, "f": 89, "g": 67,
             "h": 64, "j": 65, "k": 80, "l": 57, "m": 68, "n": 75, "n*": 98, "n~": 79, "p": 79, "r": 60,
             "r~": 65, "r~*": 73, "s": 98, "s~": 90, "t": 82, "t~": 90, "v": 58, "z": 77, "z~": 74, "_": 25}
  minimum_ratio: 0.45
  factors: []
  pauses: {",": 90, ";": 90, ":": 90, ".": 220, "!": 220, "?": 220}
  initial_pause: 100
  final_pause: 220

# yaml-language-server: $schema=../../schemas/lexicon-import.schema.json
# How `moue kb import-lexicon` turns an IPA pronunciation dictionary into lexicon.tsv (files.lexicon).
# Regenerate lexicon.tsv byte for byte:
#   pip download --no-deps gruut-lang-it==2.0.1 && tar xzf gruut_lang_it-2.0.1.tar.gz
#   moue kb import-lexicon gruut_lang_it-2.0.1/gruut_lang_it/lexicon.db --lang it -o rules/it/lexicon.tsv
provenance:
  kind: derived
  source: >-
    gruut-lang-it 2.0.1 (PyPI; rhasspy/gruut, Michael Hansen), file gruut_lang_it/lexicon.db: 29,487
    Italian pronunciations in IPA. gruut's README says its lexicons are built from open data, pointing at
    Kyubyong/pron_dictionaries (pronunciations collected from Wiktionary).
  rule: the alphabet map, rewrites and checks below (moue/kb/tools/lexicon_import.py)
  notes: >-
    The package is labelled MIT. Because the pronunciations come from Wiktionary, whose text is licensed
    CC BY-SA, lexicon.tsv is distributed under CC BY-SA 4.0 with attribution to the Wiktionary
    contributors and to gruut; the rest of moue stays LGPL-3.0-or-later (see rules/it/LEXICON-LICENSE).
alphabet: ipa
primary_stress: "ˈ"
ignore: ["ˌ", "ː", "͡"]      # secondary stress, length, tie bar (t͡ʃ is read as tʃ)
secondary_stress: "ˌ"
# IFD/Festival SAMPA writes a geminate as two identical segments, and the consonants that are long
# between vowels (gn, gli, sc, z) as two segments there (docs/sources.md#italian-sampa, docs/sources.md#italian-g2p). Wiktionary's IPA
# writes a geminate affricate as stop + affricate and the inherently long ones as one segment.
rewrites:
  - {id: geminate-tS, phones: [t, tS], becomes: [tS, tS], source: "docs/sources.md#italian-sampa: geminates are doubled symbols"}
  - {id: geminate-dZ, phones: [d, dZ], becomes: [dZ, dZ]}
  - {id: geminate-ts, phones: [t, ts], becomes: [ts, ts]}
  - {id: geminate-dz, phones: [d, dz], becomes: [dz, dz]}
  # Wiktionary writes the second element of a falling diphthong as a glide (automatico a w t o, poi p ɔ j);
  # Festival's Italian writes it as a vowel (a u t o, p O1 i), and so do this phone set and the rules:
  # 117 of 120 such entries of a random lexicon.tsv sample outside the measured lists, in Festival.
  - {id: falling-u, phones: [w], before: [vowel], after: [consonant, "#"], becomes: [u],
     source: "Festival Italian writes falling diphthongs with vowels (117/120 on a sample)"}
  - {id: falling-i, phones: [j], before: [vowel], after: [consonant, "#"], becomes: [i]}
  # Wiktionary writes the u after a consonant before a, e, i as a glide (situazione s i t w a, manuale,
  # statua); Festival and the rules (speech.yaml it.g2p.u_hiatus) keep it a vowel: 16 of 18 such entries
  # of lexicon.tsv outside the measured lists, in Festival (before o it is the diphthong uo: w, 72 of 91)
  - {id: hiatus-u, phones: [w], before: [b, d, f, l, m, n, p, r, t, v, ts, dz], after: [a, e, i, E], becomes: [u],
     source: "Festival Italian keeps the u of situazione, manuale a vowel (16 of 18 on lexicon.tsv)"}
  # and so is a final unstressed -uo after a consonant (contìnuo, indivìduo, resìduo, ànnuo: standard
  # Italian; speech.yaml it.g2p.uo_final)
  - {id: final-uo, phones: [w, o], before: [b, d, f, l, m, n, p, r, t, v, ts, dz], after: ["#"], becomes: [u, o],
     source: "standard Italian: final unstressed -uo after a consonant is two syllables (contìnuo k o n t i1 n u o, Festival)"}
  # the prefix ri- before a vowel: a hiatus, as the rules read it (speech.yaml it.g2p.ri_hiatus); gruut
  # writes a glide in most (riuscire r j u S S i r e)
  - {id: prefix-ri, phones: [r, j], before: ["#"], becomes: [r, i],
     source: "ri- + vowel is a hiatus (standard Italian; Festival 28 of 38 on a lexicon.tsv sample)"}
  - {id: initial-vio, phones: [v, j], before: ["#"], after: [o, O], becomes: [v, i],
     source: "initial vio- is a hiatus (speech.yaml it.g2p.vio_hiatus; Festival 12 of 14 gruut entries written v j o)"}
  - {id: initial-S, phones: [S, S], before: ["#"], becomes: [S],
     source: "docs/sources.md#italian-g2p: sc is long between vowels only; gruut writes 42 initial sc as ʃ ʃ (scelta, scena)"}
  - {id: long-ts, phones: [ts], before: [vowel], after: [vowel, j, w], becomes: [ts, ts],
     source: "docs/sources.md#italian-g2p: z always long between vowels"}
  - {id: long-dz, phones: [dz], before: [vowel], after: [vowel, j, w], becomes: [dz, dz]}
  - {id: long-S, phones: [S], before: [vowel], after: [vowel, j, w], becomes: [S, S],
     source: "docs/sources.md#italian-g2p: sc before e, i = S S between vowels"}
  - {id: long-J, phones: [J], before: [vowel], after: [vowel, j, w], becomes: [J, J],
     source: "docs/sources.md#italian-g2p: gn long between vowels"}
  - {id: long-L, phones: [L], before: [vowel], after: [vowel, j, w], becomes: [L, L],
     source: "docs/sources.md#italian-g2p: gli = L L between vowels"}
# docs/sources.md#italian-stress: E and O occur only in stressed syllables; an open vowel the source writes in an
# unstressed syllable (compounds: bEnvenuto) is the close one in this phone set, and in an entry the
# source left without a stress mark (nor a secondary one, nor a written accent) the one open vowel,
# if there is exactly one, is the stressed one (prova: p r ɔ v a -> p r O1 v a; stomaco).
unstressed: {E: e, O: o}
# docs/sources.md#italian-stress: a written accent marks final stress; an unwritten one is a source error.
final_stress_needs: "àèéìíòóùú"
# What spelling does not show (docs/sources.md#italian-g2p): the lexicon may choose inside these groups.
lexical:
  - [e, E]
  - [o, O]
  - [s, z]
  - [ts, dz]
  - [i, j]
  - [u, w]
# Allophones the rules place from the context (docs/sources.md#italian-g2p: n before k g = ng, before f v = nf);
# the source's choice is ignored.
allophones:
  - [n, ng, nf]
# The suffixes -zione, -sione (nouns of action, Latin -tio, -sio) are always said -zióne, -sióne: the i a
# glide, the o close and stressed (standard Italian; docs/sources.md#italian-g2p azione a ts ts j o1 n e). gruut
# has some of them otherwise (lezione l e ts ts i1 o n e, costruzione k o s t r u1 ts ts j o n e):
# source errors, left to the rules.
# So is the infinitive -are (gruut has 7 of its 3,093 -are entries otherwise: lanciare l a n tS i1 a r e,
# trascurare t r a s k u1 r a r e; 4 words in -are not stressed on it are spelled in speech.yaml: cèsare).
# And so are the participle and adjective suffixes -ànte, -àndo, -atìvo, whose stress a closed or long
# syllable holds (standard Italian; gruut has càntanti, sàltante, umilìante, lussureggìante, ìmmigrante,
# significàtivo: 13 source errors, left to the rules).
regular_endings: {zione: j o1 n e, zioni: j o1 n i, sione: j o1 n e, sioni: j o1 n i, are: a1 r e,
                  ante: a1 n t e, anti: a1 n t i, ando: a1 n d o,
                  ativo: a t i1 v o, ativa: a t i1 v a, ativi: a t i1 v i, ative: a t i1 v e}
# The adjective suffix -óso has a voiceless s in the standard (famóso [s], DOP; docs/sources.md#italian-g2p: the
# voiced one between vowels is the northern norm); gruut writes it either way. Festival says s in 47
# of 60 -oso/-osa/-osi/-ose words of a random lexicon.tsv sample outside the measured lists. Only after
# a close stressed o: rosa, prosa (O1 z a) are other words.
ending_rewrites:
  - {id: oso, ending: oso, phones: o1 z o, becomes: o1 s o, source: "standard Italian -óso (DOP)"}
  - {id: osa, ending: osa, phones: o1 z a, becomes: o1 s a}
  - {id: osi, ending: osi, phones: o1 z i, becomes: o1 s i}
  - {id: ose, ending: ose, phones: o1 z e, becomes: o1 s e}
# So have the adjective suffix -ése (cinése, calabrése) and the past participles in -éso (préso, spéso,
# accéso, diféso: standard Italian, DOP); gruut writes s in 124 of its 161 entries in -és + vowel, and z
# in 37 (accesa, spesa, cinese).
  - {id: esa, ending: esa, phones: e1 z a, becomes: e1 s a}
  - {id: ese, ending: ese, phones: e1 z e, becomes: e1 s e}
  - {id: esi, ending: esi, phones: e1 z i, becomes: e1 s i}
  - {id: eso, ending: eso, phones: e1 z o, becomes: e1 s o}
# The noun suffix -ènza, -ènze is open (partènza, assènza: standard Italian); gruut writes it so
# in 201 of its 203 entries, close in giacenza and valenza.
  - {id: enza, ending: enza, phones: e1 n ts a, becomes: E1 n ts a, source: "standard Italian -ènza; gruut 201 of 203"}
  - {id: enze, ending: enze, phones: e1 n ts e, becomes: E1 n ts e}
# docs/sources.md#italian-g2p: ci/gi + a o u, i not stressed -> silent; a stressed i is heard (farmacia, energia).
hidden_stressed: [i]

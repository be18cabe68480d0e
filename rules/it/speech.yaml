# yaml-language-server: $schema=../../schemas/speech.schema.json
# The built-in Italian text -> timed phonemes model (the embedded default timing source): ordered
# grapheme-to-phoneme rewrite rules with contexts (first matching rule wins at each position), word
# stress, a small exception lexicon, and a Klatt-style duration model. Output symbols are Festival's
# Italian SAMPA (a1 = stressed a, # = pause), so it is interchangeable with `--speech festival`.
provenance:
  kind: published
  source: "G2P: standard orthography and Festival festlex-ifd italian_lts.scm (GRAF.IT rules 19.90-21.73), as tabled in docs/sources.md#italian-g2p; durations: festlex-ifd ifd_diph_ds_dur.scm means (the model of voice_lp_diphone), docs/sources.md#festival-italian-durations; pauses as observed from Festival (docs/sources.md#festival)"
  rule: "E/O tendencies and the lexicon read off Festival's Italian output on tests/data/it_words.txt (bench/speech_agreement.py --lexicon); antepenultimate stress comes from the lexicon"
  notes: "spellings, suffixes, prefixes, inflection alternations and the verb-ending stress and quality rules are standard Italian pronunciation and morphology (DOP's marking, Serianni's Grammatica italiana), written here by hand from that standard and not checked against DOP itself (not reachable from here); where a rule also cites Festival counts, they were measured on random lexicon.tsv words outside the measured lists (bench/speech_agreement.py)"
alphabet: "abcdefghijklmnopqrstuvwxyzàèéìíîòóùú'"
transliterate: {ä: a, ë: e, ï: i, ö: o, ü: u, â: a, ê: e, ô: o, û: u, ç: c, ñ: gn}
letter_classes:
  V: [a, e, i, o, u, à, è, é, ì, í, î, ò, ó, ù, ú]
  FRONT: [e, i, è, é, ì, í, î]
  BACK: [a, o, u, à, ò, ó, ù, ú]
  C: [b, c, d, f, g, h, j, k, l, m, n, p, q, r, s, t, v, w, x, y, z]
  VOICED: [b, d, g, l, m, n, r, v]
  VELAR_KQ: [k, q]
  LABIODENTAL: [f, v]
  C_U_HIATUS: [b, c, d, f, l, m, n, p, r, t, v, z]
  A_E_I: [a, e, i, à, è, é, ì, í]
  A_E_I_O: [a, e, i, o]
  A_O: [a, o, à, ò, ó]
  O_CLOSE: [o, ó]
  E_CLOSE: [e, é]
# An unaccented i/u becomes a glide when a vowel follows it (left to right, before stress is counted):
# piano p j a1 n o, uomo w O1 m o (docs/sources.md#italian-g2p; italian_lts 21.70-21.73). Not when the two are
# the word's only vowels and end it: due d u1 e, cui k u1 i, mio, via (a final stressed vowel is written
# with its accent, docs/sources.md#italian-stress: più, già, può are the monosyllables with a diphthong).
glides: {i: j, u: w}
final_hiatus: true
rules:
  # written accents: stressed vowels (è open, é close; ò open, ó close)
  - {id: it.g2p.a_acc, in: "à", out: a, stressed: true}
  - {id: it.g2p.e_grave, in: "è", out: E, stressed: true}
  - {id: it.g2p.e_acute, in: "é", out: e, stressed: true}
  - {id: it.g2p.i_acc, in: "ì", out: i, stressed: true}
  - {id: it.g2p.i_acute, in: "í", out: i, stressed: true}
  - {id: it.g2p.i_circ, in: "î", out: i, stressed: true}
  - {id: it.g2p.o_grave, in: "ò", out: O, stressed: true}
  - {id: it.g2p.o_acute, in: "ó", out: o, stressed: true}
  - {id: it.g2p.u_acc, in: "ù", out: u, stressed: true}
  - {id: it.g2p.u_acute, in: "ú", out: u, stressed: true}
  # sc, c, g before front vowels; ci/gi + back vowel (the i is silent)
  - {id: it.g2p.sch, in: sch, out: s k, after: [FRONT], source: "docs/sources.md#italian-g2p (schema)"}
  - {id: it.g2p.sci_v_vv, in: sci, out: S S, before: [V], after: [V], source: "docs/sources.md#italian-g2p: sc before e, i = S S between vowels"}
  - {id: it.g2p.sci_v, in: sci, out: S, after: [V], source: "italian_lts 20.40"}
  - {id: it.g2p.sc_front_vv, in: sc, out: S S, before: [V], after: [FRONT], source: "pesce p e1 S S e (Festival)"}
  - {id: it.g2p.sc_front, in: sc, out: S, after: [FRONT], source: "italian_lts 20.45"}
  - {id: it.g2p.cci_v, in: cci, out: tS tS, after: [V]}
  - {id: it.g2p.cc_front, in: cc, out: tS tS, after: [FRONT]}
  - {id: it.g2p.cch, in: cch, out: k k}
  - {id: it.g2p.ci_v, in: ci, out: tS, after: [V], source: "italian_lts 20.70 (ci+V)"}
  - {id: it.g2p.c_front, in: c, out: tS, after: [FRONT]}
  - {id: it.g2p.ch, in: ch, out: k}
  - {id: it.g2p.cqu, in: cq, out: k k}
  - {id: it.g2p.qu, in: qu, out: k w, source: "italian_lts 19.90"}
  - {id: it.g2p.c, in: c, out: k}
  - {id: it.g2p.ggi_v, in: ggi, out: dZ dZ, after: [V]}
  - {id: it.g2p.gg_front, in: gg, out: dZ dZ, after: [FRONT], source: "leggere l e dZ dZ E1 r e (Festival)"}
  - {id: it.g2p.ggh, in: ggh, out: g g}
  - {id: it.g2p.gn_vv, in: gn, out: J J, before: [V], source: "legna l e1 J J a (Festival)"}
  - {id: it.g2p.gn, in: gn, out: J, source: "italian_lts 20.27"}
  - {id: it.g2p.gli_v_vv, in: gli, out: L L, before: [V], after: [V], source: "figlio f i1 L L o (Festival)"}
  - {id: it.g2p.gl_i_vv, in: gl, out: L L, before: [V], after: [i], source: "docs/sources.md#italian-g2p: gli = L L between vowels (figli, degli)"}
  - {id: it.g2p.gli_v, in: gli, out: L, after: [V]}
  - {id: it.g2p.gli, in: gl, out: L, after: [i], source: "italian_lts 20.15-20.23 (gli)"}
  - {id: it.g2p.gi_v, in: gi, out: dZ, after: [V]}
  - {id: it.g2p.g_front, in: g, out: dZ, after: [FRONT]}
  - {id: it.g2p.gh, in: gh, out: g}
  - {id: it.g2p.g, in: g, out: g}
  - {id: it.g2p.h, in: h, out: [], comment: "h is silent"}
  # z: zz and z before i+V are double ts; initial z before a vowel is dz (zero) except before i (zia)
  - {id: it.g2p.izzare, in: zz, out: dz dz, before: [V, C, i], after: [a],
     source: "the verb suffix -izzare is voiced (utilizza, organizzato, realizzare: standard Italian; Festival agrees on words outside the measured lists), not rizzare, pizza"}
  - {id: it.g2p.izzare_cc, in: zz, out: dz dz, before: [V, C, C, i], after: [a],
     source: "-izzare after a consonant pair too (cristallizzare, ammortizzare, cicatrizzare: standard Italian; lexicon.tsv), not drizzare, strizzare, schizzare"}
  - {id: it.g2p.zz, in: zz, out: ts ts}
  - {id: it.g2p.zi_v, in: z, out: ts ts, before: [V], after: [i, V], source: "italian_lts 21.05-21.35 (V z i V)"}
  - {id: it.g2p.zi_final, in: z, out: ts ts, before: [V], after: [i, "#"],
     source: "the plural of -zio keeps its ts ts (servizio servizi, spazio spazi, negozio negozi: standard Italian)"}
  - {id: it.g2p.z_vv, in: z, out: dz dz, before: [V], after: [V], source: "italian_lts (V z V -> dz dz)"}
  - {id: it.g2p.z_init_i, in: z, out: ts, before: ["#"], after: [i]}
  - {id: it.g2p.z_init_u, in: z, out: ts, before: ["#"], after: [u]}
  - {id: it.g2p.z_init, in: z, out: dz, before: ["#"], after: [V]}
  - {id: it.g2p.z, in: z, out: ts}
  # s voicing before voiced consonants
  - {id: it.g2p.s_voiced, in: s, out: z, after: [VOICED], source: "docs/sources.md#italian-g2p (sbaglio, smalto)"}
  - {id: it.g2p.s_oso, in: s, out: s, before: [O_CLOSE], after: [A_E_I_O, "#"],
     source: "the suffix -óso keeps a voiceless s (famoso, nervoso: standard Italian, DOP; see lexicon-import.yaml ending_rewrites)"}
  - {id: it.g2p.s_ese, in: s, out: s, before: [E_CLOSE], after: [A_E_I_O, "#"],
     source: "the suffix -ése and the participles in -éso keep a voiceless s (genovése, scéso, stéso: standard Italian, DOP; see lexicon-import.yaml ending_rewrites)"}
  - {id: it.g2p.s_prefix_ri, in: s, out: s, before: ["#", r, i], after: [V],
     source: "the s after the prefix ri- stays voiceless (risultato, risulta, risalire: docs/sources.md#italian-g2p)"}
  - {id: it.g2p.s_vv, in: s, out: z, before: [V], after: [V], source: "V s V -> z, the northern norm that Festival's lexicon mostly follows (docs/sources.md#italian-g2p; esame, isola, rosa)"}
  - {id: it.g2p.s, in: s, out: s}
  # n before velars and labiodentals
  - {id: it.g2p.n_velar_c, in: n, out: ng, after: [c, BACK], source: "italian_lts 20.92-21.00 (banca)"}
  - {id: it.g2p.n_velar_ch, in: n, out: ng, after: [c, h]}
  - {id: it.g2p.n_velar_cc, in: n, out: ng, after: [c, C]}
  - {id: it.g2p.n_velar_g, in: n, out: ng, after: [g, BACK], source: "ingordo i ng g o1 r d o"}
  - {id: it.g2p.n_velar_gh, in: n, out: ng, after: [g, h]}
  - {id: it.g2p.n_velar_gc, in: n, out: ng, after: [g, C]}
  - {id: it.g2p.n_velar_kq, in: n, out: ng, after: [VELAR_KQ]}
  # and before a g or c ending the word (loans: king k i1 ng g, song, inc; Festival: 22 of 22 words in
  # -ng of the wordfreq ranks read on 2026-12-13)
  - {id: it.g2p.n_velar_g_end, in: n, out: ng, after: [g, "#"]}
  - {id: it.g2p.n_velar_c_end, in: n, out: ng, after: [c, "#"]}
  - {id: it.g2p.n_labiodental, in: n, out: nf, after: [LABIODENTAL]}
  - {id: it.g2p.x, in: x, out: k s}
  - {id: it.g2p.y, in: y, out: i, hiatus: true,
     source: "y is the vowel i, never a glide (yes i E1 s, layout l a i o u1 t; Festival: 15 of 19 words with y before a vowel of the ranks read on 2026-12-13)"}
  - {id: it.g2p.k, in: k, out: k}
  - {id: it.g2p.j, in: j, out: j}
  # a w after a vowel that ends the word (or comes before its final s) is the vowel u of a falling
  # diphthong, as Festival's Italian reads it (show s O1 u, now, view, news n E1 u s)
  - {id: it.g2p.w_final, in: w, out: u, before: [V], after: ["#"]}
  - {id: it.g2p.w_final_s, in: w, out: u, before: [V], after: [s, "#"]}
  - {id: it.g2p.w, in: w, out: w}
  - {id: it.g2p.b, in: b, out: b}
  - {id: it.g2p.d, in: d, out: d}
  - {id: it.g2p.f, in: f, out: f}
  - {id: it.g2p.l, in: l, out: l}
  - {id: it.g2p.m, in: m, out: m}
  - {id: it.g2p.n, in: n, out: n}
  - {id: it.g2p.p, in: p, out: p}
  - {id: it.g2p.r, in: r, out: r}
  - {id: it.g2p.t, in: t, out: t}
  - {id: it.g2p.v, in: v, out: v}
  - {id: it.g2p.q, in: q, out: k}
  - {id: it.g2p.a, in: a, out: a}
  - {id: it.g2p.e, in: e, out: e}
  # the prefix ri- keeps its i a syllable before a vowel (ri-uscire, ri-empire, ri-unione: standard
  # Italian word formation; Festival: 28 of 38 words in ri + vowel of a random lexicon.tsv sample
  # outside the measured lists); see lexicon-import.yaml prefix-ri
  - {id: it.g2p.ri_hiatus, in: i, out: i, hiatus: true, before: ["#", r], after: [V],
     source: "ri- + vowel is a hiatus (riuscire r i u S S i1 r e: standard Italian, Festival)"}
  # so is the i of an initial vio- (viola, violento, violino: standard Italian; Festival: 13 of 15
  # lexicon.tsv words in vio- outside the measured lists); see lexicon-import.yaml initial-vio
  - {id: it.g2p.vio_hiatus, in: i, out: i, hiatus: true, before: ["#", v], after: [o],
     source: "initial vio- is a hiatus (violento v i o l E1 n t o: standard Italian, Festival)"}
  # the i of avviare, inviare, rinviare, deviare keeps its syllable before a, o, as in their forms
  # stressed on it (avvìo, invìo, rinvìo, devìo: standard Italian; gruut avviare, inviare, rinviare,
  # deviare; Festival avviato, inviata, deviazione: 10 of 10 such words of the wordfreq ranks read; not
  # before e: avviène is avvenire's)
  - {id: it.g2p.avvia_hiatus, in: i, out: i, hiatus: true, before: ["#", a, v, v], after: [A_O],
     source: "avviare a v v i a1 r e (standard Italian, gruut, Festival)"}
  - {id: it.g2p.invia_hiatus, in: i, out: i, hiatus: true, before: ["#", i, n, v], after: [A_O],
     source: "inviare i nf v i a1 r e (standard Italian, gruut, Festival)"}
  - {id: it.g2p.rinvia_hiatus, in: i, out: i, hiatus: true, before: ["#", r, i, n, v], after: [A_O],
     source: "rinviare r i nf v i a1 r e (standard Italian, gruut)"}
  - {id: it.g2p.devia_hiatus, in: i, out: i, hiatus: true, before: ["#", d, e, v], after: [A_O],
     source: "deviare d e v i a1 r e (standard Italian, gruut, Festival)"}
  - {id: it.g2p.i, in: i, out: i}
  - {id: it.g2p.o, in: o, out: o}
  # a final unstressed -uo after a consonant is two syllables (contìnuo, indivìduo, resìduo, ànnuo:
  # standard Italian; Festival); a stressed final uo is written with its accent (può)
  - {id: it.g2p.uo_final, in: u, out: u, hiatus: true, before: [C_U_HIATUS], after: [o, "#"],
     source: "standard Italian: final -Cuo is u + o (continuo k o n t i1 n u o: Festival)"}
  - {id: it.g2p.u_hiatus, in: u, out: u, hiatus: true, before: [C_U_HIATUS], after: [A_E_I],
     source: "after a consonant (not q, g, s) u keeps its syllable before a, e, i (continua, attuale, situazione, manuale, distribuire: standard Italian; Festival: 120 of 150 such words of a random lexicon.tsv sample outside the measured lists)"}
  - {id: it.g2p.u, in: u, out: u}
stress:
  default: penultimate
  monosyllables: true
  # Lexicons list lemmas: an unlisted word of three syllables in -ano, -ono is mostly a verb's third
  # person plural, stressed like its singular on the stem (pàrlano, dìcono, èrano, pòssono; nouns
  # and adjectives in -ano, -ono such as romano, divano, suono are listed). On the word lists of
  # 2026-12-13 the unlisted words of this shape were 12 of 13 antepenultimate in Festival (not Milano).
  positions:
    # A word ending in a consonant is no Italian word of the lexicons (truncations such as aver, signor
    # are read from their full form first): mostly a loan or a name (twitter, leader, forum, madrid).
    # Their own language's stress is not in the letters; Festival's Italian letter-to-sound rules put
    # it on the last vowel (it.s.consonant_final), so the built-in reads them as the Festival backend
    # does. Three English endings come first, as Festival reads them too (the first rule that fits wins):
    # -ing, -ent, -ard unstressed (shopping, talent, edward: Festival 20 of 21 unlisted such words of the
    # ranks read on 2026-12-13), and a final vowel + y (+ s) stressed on that vowel (day, okay, money,
    # boys: 26 of 27), not on the y.
    - {id: it.s.ing, endings: [ing], min_vowels: 2, position: penultimate,
       source: "Festival's Italian: the syllable before -ing stressed in 9 of 9 unlisted words of the ranks read on 2026-12-13"}
    - {id: it.s.ent_ard, endings: [ent, ents, ard, ards], min_vowels: 2, position: penultimate,
       source: "Festival's Italian: -ent, -ard unstressed in 11 of 12 unlisted words"}
    - {id: it.s.vowel_y, endings: [ay, ey, oy, uy, ays, eys, oys, uys], min_vowels: 2, position: penultimate,
       source: "Festival's Italian: the vowel before a final y stressed in 26 of 27 unlisted words"}
    - {id: it.s.vowel_w, endings: [aw, ew, ow, aws, ews, ows], min_vowels: 2, position: penultimate,
       source: "Festival's Italian: the vowel before a final w stressed (show, news, view)"}
    # a word ending in two consonant letters or more (network, project, albert, sound) keeps the
    # penultimate, as Festival reads them; only a single final consonant draws the stress to the end
    - {id: it.s.consonant_cluster_final, endings: [b, c, d, f, g, h, k, l, m, n, p, q, r, s, t, v, w, x, z],
       final_class: C, min_final: 2, min_vowels: 2, position: penultimate,
       source: "Festival's Italian: the penultimate vowel stressed in 47 of 54 unlisted words ending in 2+ consonant letters of the wordfreq ranks read on 2026-12-13"}
    - {id: it.s.consonant_final, endings: [b, c, d, f, g, h, k, l, m, n, p, q, r, s, t, v, w, x, z], min_vowels: 2,
       position: final,
       source: "Festival's Italian (voice_lp_diphone) on the unlisted consonant-final words of the wordfreq ranks read on 2026-12-13 (1-2400, 2701-3000, 3901-5400, 6301-7900, 9401-14000): the last vowel stressed in 240 of 390, the one before it in 123 (names and loans in Festival's lexicon: london, miller)"}
    # but -iano is the adjective and name suffix (cristiano, indiano, luciano, siriano: penultimate in
    # all 18 three-syllable lexicon.tsv words in -iano); the verbs (càmbiano, stùdiano) are read from
    # their singular by it.sfx.plural_3 first, the subjunctives of the irregular verbs are spelled
    - {id: it.s.iano, endings: [iano], vowels: 3, position: penultimate,
       source: "lexicon.tsv: 18 of 18 three-syllable words in -iano stressed on -àno (anziano, cristiano, foggiano)"}
    - {id: it.s.plural_3, endings: [ano, ono], vowels: 3, position: antepenultimate,
       source: "verb third person plural, stem stress (standard Italian; Festival: dicono, furono, vengono)"}
    # longer words in -ono too (esìstono, prodùcono, rimàngono); longer ones in -ano are mostly
    # adjectives stressed on -àno (americano, siciliano), so they keep the default
    - {id: it.s.plural_3_long, endings: [ono], min_vowels: 4, position: antepenultimate,
       source: "verb third person plural of -ere, -ire verbs, stem stress (standard Italian conjugation)"}
    # the adjective suffixes -àbile, -ìbile, -évole (affidàbile, possìbile, piacévole: standard Italian;
    # Festival: 370 of 371 such words of a random lexicon.tsv sample outside the measured lists)
    # the third person plural of the passato remoto and of the imperfect subjunctive keeps the stress of
    # the singular (dovèttero, rimàsero, vìdero, vénnero, fóssero: standard Italian conjugation)
    - {id: it.s.remoto_plural, endings: [ttero, sero, ssero, dero, nnero, llero, ppero, bbero, cquero], min_vowels: 3,
       position: antepenultimate,
       source: "passato remoto 3rd plural = singular + -ro (dovètte dovèttero, rimàse rimàsero: standard Italian conjugation, Serianni XI)"}
    # the infinitive of the second conjugation is stressed on its stem (prèndere, vìvere, cèdere)
    # before these endings (lexicon.tsv, counted on 2026-12-13; the infinitives in -ére are vedére,
    # tenére, cadére, godére, temére...)
    - {id: it.s.ere_stem, endings: [ndere, ngere, ttere, rgere, ggere, lgere, scere, rrere, lvere, rcere, rdere,
                                    ncere, ssere, rnere, mpere, stere, ltere, rtere, lcere, rmere, mmere, ddere,
                                    idere, udere, imere, ivere, umere, igere, cedere, uovere, uocere, uotere, odere,
                                    emere, etere, iedere, ogliere, utere, ucere, evere, guere, mbere, ellere],
       min_vowels: 3, position: antepenultimate,
       source: "lexicon.tsv: 319 of 325 words in the consonant-pair and -id-, -ud-, -im-, -iv-, -um-, -ig- endings antepenultimate (not leggére light, clistère), 55 of 61 in the others (cèdere, muòvere, esplòdere, prèmere, chièdere, cògliere, ricévere; not godére, podére, temére)"}
    # learned suffixes unstressed themselves, the syllable before them stressed (termòmetro, artìcolo,
    # carbonìfero, cancerògeno, ipòtesi, anònimo, anàlisi, centèsimo, capìtolo, règola; lexicon.tsv,
    # counted on 2026-12-13)
    - {id: it.s.learned_suffix, endings: [metro, metri, icolo, icola, icoli, icole, acolo, acoli, ucolo, ucola,
                                          ucoli, ucole, ifero, ifera, iferi, ifere, ogeno, ogena, ogeni, genesi,
                                          onimo, onima, onimi, onime, alisi, tesi, esimo, esima, esimi, esime,
                                          tolo, toli, golo, goli, bolo, boli, bola, bole, tola, tole, gola, gole,
                                          volo, vola, voli, colo, cola, coli, cole, dolo, dola, doli, dole, polo, pola,
                                          poli, pole, folo, fola, foli, fole],
       min_vowels: 3, position: antepenultimate,
       source: "lexicon.tsv: -metro 66 of 68, -icolo/-acolo/-ucolo 42 of 43, -ifero 29 of 29, -ogeno 18 of 18, -genesi 23 of 23, -onimo 17 of 17, -alisi 7 of 7, -tesi 11 of 11, -esimo 41 of 42, -tolo/-golo/-bolo 56 of 56, -tola/-gola 37 of 39 antepenultimate (not pistòla); -olo, -ola after v, c, d, p, f 208 of 218 (càvolo, bròccolo, gòndola, cùpola; not -nòlo, -ròlo: campagnòlo, paròla)"}
    - {id: it.s.abile, endings: [abile, abili, ibile, ibili, evole, evoli], min_vowels: 3, position: antepenultimate,
       source: "the suffixes -àbile, -ìbile, -évole are stressed before them (standard Italian)"}
    # English words in consonant + y of three or more syllables (privacy, policy, community): Festival's
    # Italian stresses the third syllable from the end in all 23 such unlisted words of the wordfreq
    # ranks read on 2026-12-13 (two-syllable ones, party, the penultimate by default)
    - {id: it.s.english_y, endings: [by, cy, dy, fy, gy, hy, ky, ly, my, ny, py, ry, sy, ty, vy, xy, zy],
       min_vowels: 3, position: antepenultimate,
       source: "Festival's Italian: 23 of 23 unlisted words in consonant + y of 3+ syllables antepenultimate"}
    # the second person plural imperative keeps its stress before a clitic pronoun (dàtemi, ditemi,
    # fàtelo, lasciàtemi, smettétela: standard Italian; the forms of -ate, -ete, -ite
    # + clitic; Festival's letter-to-sound rules read them datèmi)
    - {id: it.s.imperative_clitic, endings: [atemi, ateti, ateci, atevi, atelo, atela, ateli, atele, atene, atesi, ategli, etemi, eteti, eteci, etevi, etelo, etela, eteli, etele, etene, etesi, etegli, itemi, iteti, iteci, itevi, itelo, itela, iteli, itele, itene, itesi, itegli],
       min_vowels: 3, position: antepenultimate,
       source: "imperative 2nd plural + enclitic pronoun, stress kept on the imperative (standard Italian)"}
    # learned suffixes stressed on the syllable before them, as lexicon.tsv lists them (counted on
    # 2026-12-13): -ide, -idi, -ido (àcido, lìquido, asteròide: 256 of 274; not the compounds in -cìda,
    # -guìda), -ologo, -ografo (archeòlogo, biògrafo: 117 of 120), -udine, -igine, -agine (abitùdine,
    # orìgine, indàgine, stupidàggine: 48 of 48), -aneo (contemporàneo, istantàneo: 21 of 24)
    - {id: it.s.cida, endings: [cida, guida], min_vowels: 3, position: penultimate,
       source: "lexicon.tsv: the compounds in -cìda, -guìda (insetticìda, autoguìda) penultimate, 14 of 15 such words (not àcida); -cide, -cidi are antepenultimate (àcidi, coccìdi: 18 of 19)"}
    - {id: it.s.ide, endings: [ide, idi, ido], min_vowels: 3, position: antepenultimate,
       source: "lexicon.tsv: 256 of 274 words of 3+ syllables in -ide, -idi, -ido, -ida antepenultimate; -ida left out: the unlisted ones are mostly verbs of -idare (affìda, confìda)"}
    - {id: it.s.ologo, endings: [ologo, ologa, ologi, ologhe, ografo, ografa, ografi, ografe], min_vowels: 4,
       position: antepenultimate,
       source: "lexicon.tsv: 117 of 120 words in -ologo, -ografo and their inflections antepenultimate"}
    - {id: it.s.udine, endings: [udine, udini, igine, igini, agine, agini, aggine, aggini, uggine, iggine], min_vowels: 3,
       position: antepenultimate,
       source: "lexicon.tsv: 28 of 28 words in -udine, -igine, -agine antepenultimate, 20 of 20 in -aggine, -uggine, -iggine"}
    - {id: it.s.aneo, endings: [aneo, anea, anei, anee], min_vowels: 4, position: antepenultimate,
       source: "lexicon.tsv: 21 of 24 words in -aneo and its inflections stressed on its a"}
    # the adjective suffix -ico (màgico, stratègico, telefònico: standard Italian; the few in -ìco, amìco,
    # antìco, fatìca, are lemmas the lexicons list); Festival: 16 of the 19 unlisted words in -ico,
    # -ica, -ici, -iche of the wordfreq ranks read on 2026-12-13 stressed before it
    - {id: it.s.ico, endings: [ico, ica, ici, iche], min_vowels: 3, position: antepenultimate,
       source: "the suffix -ico is stressed on the syllable before it (standard Italian)"}
    # the absolute superlative -ìssimo (bellìssimo, benìssimo: standard Italian, Serianni VII)
    - {id: it.s.superlative, endings: [issimo, issima, issimi, issime], min_vowels: 3, position: antepenultimate,
       source: "the superlative suffix -ìssimo is stressed on its first i (standard Italian)"}
    # The imperfect's third person plural keeps the stress of its singular (avéva, avévano), and so do
    # the imperfect subjunctive's and the conditional's (avésse, avéssero; avrèbbe, avrèbbero) and the
    # strong past's (dìsse, dìssero; èbbe, èbbero): standard Italian conjugation (Serianni, Grammatica
    # italiana XI); nouns of these shapes are listed.
    - {id: it.s.imperfect_3pl, endings: [avano, evano, ivano], min_vowels: 4, position: antepenultimate,
       source: "imperfect third person plural: andàvano, avévano, finìvano (standard Italian conjugation)"}
    - {id: it.s.ssero_bbero, endings: [ssero, bbero], min_vowels: 3, position: antepenultimate,
       source: "imperfect subjunctive, conditional, strong past third person plural: avéssero, fóssero, sarèbbero, dìssero"}
  # e/E and o/O are not written; these tendencies were read off Festival's Italian lexicon
  # (tests/data/it_words.txt): a stressed e is open in a closed syllable and close in an open one;
  # the o of the diphthong uo is open.
  # Endings whose stressed vowel the spelling does not show, written as dictionaries print them: an
  # unaccented word ending in one, two letters or more before it, is read with that accent (fotografia
  # as fotografìa). Counted on lexicon.tsv on 2026-12-13: the stressed ì of these Greek suffixes in 534
  # of its 535 words in them (not Germania), and of -erìa, -erìe (pizzerìa, galleria) in 92 of 102 (not
  # materia, arteria, miseria, serie, which are listed)
  accented_endings:
    - {id: it.s.greek_ia, endings: [logìa, logìe, urgìa, urgìe, ergìa, ergìe, algìa, algìe, fagìa, gogìa, gogìe, tegìa,
                                     tegìe, grafìa, grafìe, metrìa, metrìe, fobìa, fobìe, patìa, patìe, terapìa, terapìe,
                                     crazìa, crazìe, tomìa, tomìe, scopìa, scopìe, nomìa, nomìe, archìa, archìe, fonìa,
                                     fonìe, iatrìa, iatrìe, manzìa, manzìe, manìa, manìe, tropìa, tropìe, filìa, filìe,
                                     fasìa, fasìe, termìa, termìe, estesìa, estesìe, essìa, essìe, cronìa, cronìe, sofìa,
                                     sofìe],
       source: "lexicon.tsv: the i stressed in 534 of 535 words in these endings (biologìa, fotografìa, geometrìa: standard Italian)"}
    - {id: it.s.eria, endings: [erìa, erìe],
       source: "lexicon.tsv: -erìa, -erìe stressed on the i in 92 of 102 words (pizzerìa, galleria; not materia, serie); -erìe so that the plural reads like -erìa"}
  quality:
    # English words: a stressed e, o before a final y is open (money m o n E1 i, hey, boy: Festival 13 of
    # 14), and so is one in a word in consonant + y (it.s.english_y: policy p O1 l i k i, energy, only:
    # 22 of the 25 unlisted ones of the ranks read on 2026-12-13)
    - {id: it.q.ey, vowel: e, becomes: E, endings: [ey, eys], source: "Festival's Italian: 9 of 10 -ey words open"}
    - {id: it.q.oy, vowel: o, becomes: O, endings: [oy, oys], source: "Festival's Italian: 4 of 4 -oy words open"}
    - {id: it.q.english_y_e, vowel: e, becomes: E, endings: [by, cy, dy, fy, gy, hy, ky, ly, my, ny, py, ry, sy, ty, vy, xy, zy],
       source: "Festival's Italian: 12 of 13 stressed e open"}
    - {id: it.q.english_y_o, vowel: o, becomes: O, endings: [by, cy, dy, fy, gy, hy, ky, ly, my, ny, py, ry, sy, ty, vy, xy, zy],
       source: "Festival's Italian: 10 of 12 stressed o open"}
    # verb endings: an unlisted word is most often an inflected verb (lexicons list the infinitive)
    - {id: it.q.esse, vowel: e, becomes: e, endings: [esse, essi, essero, essimo],
       source: "imperfect subjunctive -ésse, -éssi, -éssero, -éssimo is close (avésse, potéssi: standard Italian, DOP)"}
    - {id: it.q.mettere, vowel: e, becomes: e, endings: [metto, metti, mette, mettono, messo, messa, messi, messe],
       source: "the compounds of méttere keep its close e (perméttere permétte permésso, prométtere proméssa: DOP)"}
    - {id: it.q.ete_clitic, vowel: e, becomes: e, endings: [etemi, eteti, eteci, etevi, etelo, etela, eteli, etele, etene, etesi, etegli],
       source: "the imperative -éte keeps its close e before a clitic (smettétela, vedételo: standard Italian)"}
    - {id: it.q.evano, vowel: e, becomes: e, endings: [evano],
       source: "imperfect third person plural -évano is close, as its singular -éva (credévano: standard Italian, DOP)"}
    - {id: it.q.emmo, vowel: e, becomes: e, endings: [emmo],
       source: "first person plural -émmo of the conditional and the past is close (avrémmo, avémmo: DOP)"}
    - {id: it.q.rei, vowel: e, becomes: E, endings: [rei],
       source: "conditional first person -rèi is open (avrèi, vorrèi, sarèi: standard Italian, DOP)"}
    - {id: it.q.mente, vowel: e, becomes: e, endings: [mente, mento, menti],
       source: "the adverb suffix -ménte and the noun suffix -ménto are close (standard Italian, DOP; Festival: 157 of 157 such words of a random sample of lexicon.tsv outside the measured lists)"}
    - {id: it.q.esco, vowel: e, becomes: e, before: [s], endings: [esco, eschi],
       source: "the suffix -ésco is close (tedésco, frésco: standard Italian; Festival: 9 of 10 words of that sample); not -esca, whose pèsca (peach) is open: the feminine comes from the masculine by inflection"}
    - {id: it.q.etta, vowel: e, becomes: e, endings: [etta], source: "bicicletta b i tS i k l e1 t t a (Festival)"}
    - {id: it.q.etto, vowel: e, becomes: e, endings: [etto, etti],
       source: "the diminutive -étto and its plural (standard Italian; lexicon.tsv: 110 of 157 words in -etto, -etti close, the open ones Latin -ectus: affètto, dialètto)"}
    - {id: it.q.ezza, vowel: e, becomes: e, endings: [ezza], source: "-ezza is close (bellezza, altezza: Festival)"}
    # a stressed e or o right before another vowel is open (idèa, musèo, sèi, lèi, pòi, eròi: standard
    # Italian; Festival: e 72 of 77, o 27 of 33 of such words of all kinds on the wordfreq ranks read on
    # 2026-12-13), but the function words dei, nei, quei, noi, voi, coi (lexicon)
    - {id: it.q.e_hiatus, vowel: e, becomes: E, before: [a, e, i, o, u],
       source: "e before a vowel open (Festival 72 of 77 such words)"}
    - {id: it.q.o_hiatus, vowel: o, becomes: O, before: [a, e, i, o, u],
       source: "o before a vowel open (Festival 27 of 33 such words)"}
    # a proparoxytone's stressed o in an open syllable is open (pòvero, còmodo, -òlogo,
    # telefònico: Festival 114 of 120 such words of all kinds on the ranks read on 2026-12-13, and 19
    # of 19 unlisted); its e mostly so (84 of 129, unlisted 18 of 28)
    - {id: it.q.evole, vowel: e, becomes: e, endings: [evole, evoli],
       source: "the suffix -évole is close (piacévole, amichévole: standard Italian; lexicon.tsv 68 of 68)"}
    - {id: it.q.ografo, vowel: o, becomes: O, endings: [ografo, ografa, ografi, ografe],
       source: "-ògrafo is open (biògrafo, fotògrafo: standard Italian; lexicon.tsv 31 of 39)"}
    - {id: it.q.o_proparoxytone, vowel: o, becomes: O, vowels_after: 2, closed_syllable: false,
       source: "Festival: 114 of 120 proparoxytones stressed on o in an open syllable have O"}
    # in a closed syllable too (apòstolo, agnòstico, còrsica, tòlgono), but before n d, r r, S S, m p,
    # ng g (confóndere, córrere, conóscere, rómpere, póngono: the verbs of -óndere, -órrere, -óscere)
    - {id: it.q.o_proparoxytone_close, vowel: o, becomes: o, vowels_after: 2, coda: ["n d", "r r", "S S", "m p", "ng g"],
       source: "lexicon.tsv: a proparoxytone's stressed o before n d, r r, S S, m p, ng g close in 41 of 47"}
    - {id: it.q.o_proparoxytone_closed, vowel: o, becomes: O, vowels_after: 2, closed_syllable: true,
       source: "lexicon.tsv: before other consonant groups open in 270 of 316"}
    - {id: it.q.escere, vowel: e, becomes: e, vowels_after: 2, coda: ["S S"],
       source: "créscere and its compounds are close (standard Italian; lexicon.tsv 6 of 6)"}
    - {id: it.q.e_proparoxytone, vowel: e, becomes: E, vowels_after: 2,
       source: "Festival: 84 of 129 proparoxytones stressed on e in an open syllable have E (closed: 107 of 149)"}
    - {id: it.q.egio, vowel: e, becomes: E, coda: [dZ],
       source: "a stressed e before a single dZ is open (collègio, privilègio, règio, egrègio: standard Italian; lexicon.tsv 13 of 15)"}
    - {id: it.q.ene, vowel: e, becomes: E, coda: [n], endings: [ene],
       source: "-ène is open (bène, gène, benzène, -cène: lexicon.tsv 39 of 40 words in -ene stressed there, not -iene)"}
    - {id: it.q.e_palatal, vowel: e, becomes: e, before: [tS, dZ, J, L],
       source: "e before a long palatal or affricate stays close (legge, legno, freccia, degli: Festival)"}
    - {id: it.q.je, vowel: e, becomes: E, after: [j],
       source: "the diphthong ie from Latin short e is open /jE/ (piede, ieri, miele, pensiero, -iere, -iera: standard Italian, docs/sources.md#italian-stress lexical quality; Festival agrees)"}
    # a final syllable closed by consonants (loans and names, stressed by it.s.consonant_final) has an
    # open vowel, except before a single final r (twitter, leader; signor, color): Festival's letter-to-sound
    # rules, measured on all the words of the ranks of it.s.consonant_final, listed or not: e open in 98
    # of 107, -er close in 52 of 54 (not -ier: it.q.je); o open in 120 of 126, -or close in 16 of 17 (not -uor: it.q.uo)
    # the stressed e, o of a word ending in two consonant letters or more (a loan: network, project,
    # concept, sound) are open, as Festival says them
    - {id: it.q.loan_e, vowel: e, becomes: E, final_class: C, min_final: 2,
       source: "Festival's Italian: stressed e open in 58 of 62 words ending in 2+ consonant letters of the wordfreq ranks read on 2026-12-13"}
    - {id: it.q.loan_o, vowel: o, becomes: O, final_class: C, min_final: 2,
       source: "Festival's Italian: stressed o open in 63 of 71 such words (not shopping)"}
    - {id: it.q.er_final, vowel: e, becomes: e, last_syllable: true, endings: [er],
       source: "a final -er is close (Festival: 52 of 54 such words)"}
    # a stressed e before r, l, m, k, b, a vowel after them, is open in most words of lexicon.tsv
    # (sevèro, mistèro, -èra, candèla, fedèle, problèma, bibliotèca, plèbe; counted on 2026-12-13), but
    # the infinitive -ére (vedére, possedére: standard Italian conjugation)
    - {id: it.q.ere_infinitive, vowel: e, becomes: e, last_syllable: false, endings: [ere],
       source: "the infinitive of the second conjugation stressed on -ére is close (standard Italian)"}
    - {id: it.q.remo, vowel: e, becomes: e, endings: [remo],
       source: "the future first person plural -rémo is close (saremo, andremo: standard Italian conjugation)"}
    - {id: it.q.ecchio, vowel: e, becomes: e, coda: ["k k j"],
       source: "-écchio is close (orécchio, parécchio, sécchio: standard Italian; lexicon.tsv 9 of 11, not vècchio)"}
    - {id: it.q.e_open_before, vowel: e, becomes: E, last_syllable: false, coda: [r, l, m, k, b],
       source: "lexicon.tsv stressed e open before r 310 of 373, l 63 of 77, m 67 of 71, k 40 of 44, b 19 of 23"}
    # e before g + the glide w is close (trégua, eségue, perséguo: standard Italian; lexicon.tsv
    # séguito, strégua; Festival tregua, esegue): g w does not close its syllable as two consonants do
    - {id: it.q.egu, vowel: e, becomes: e, coda: ["g w"],
       source: "standard Italian -égu- (trégua, ségue); lexicon.tsv 2 of 2, Festival 2 of 2 on the read ranks"}
    - {id: it.q.e_closed, vowel: e, becomes: E, closed_syllable: true,
       source: "festa, ferro, dente, centro (Festival); a final closed syllable: hotel, internet, games (Festival: 98 of 107)"}
    - {id: it.q.oria, vowel: o, becomes: O, endings: [oria], source: "-oria (memoria, storia: Festival)"}
    - {id: it.q.orio, vowel: o, becomes: O, endings: [orio]}
    # a stressed o before consonants and the glide j is open (stòria, òdio, petròlio, negòzio,
    # episòdio, colòquio: Latin short o before a hiatus; lexicon.tsv 228 of 238 words with such an o,
    # counted on 2026-12-13, but gónfio, sóffio and dóppio close)
    - {id: it.q.o_before_glide, vowel: o, becomes: O, coda_ends: [j],
       source: "lexicon.tsv: stressed o before consonants + j open in 228 of 238 entries"}
    - {id: it.q.uo, vowel: o, becomes: O, after: [w], source: "uomo, buono, cuore, fuoco (Festival)"}
    # a stressed o before these consonants, a vowel after them, is open in most words of lexicon.tsv
    # (scuòla, nòta, fuòco, lògo, mòdo, uòmo, glòbo, elògio, pòggio, svòlgere, risòlvere, tòrcere;
    # counted on 2026-12-13 over every stressed o, Festival on the read ranks alike); before n, r, s it
    # stays close (-óne, -óre, -óso), and so do the participles of -dùrre
    - {id: it.q.dotto, vowel: o, becomes: o, endings: [dotto, dotta, dotti, dotte],
       source: "the participles of -dùrre are close (prodótto, condótto, ridótto: standard Italian)"}
    - {id: it.q.oro, vowel: o, becomes: O, endings: [oro],
       source: "-òro is open (còro, decòro, tesòro, allòro: lexicon.tsv 22 of 26; lavóro, lóro are listed)"}
    - {id: it.q.o_open_before, vowel: o, becomes: O, last_syllable: false,
       coda: [l, t, k, g, d, m, b, "t t", dZ, "dZ dZ", "l dZ", "l v", "r tS"],
       source: "lexicon.tsv stressed o open before l 228 of 244, t 105 of 114, k 24 of 26, g 19 of 28, d 56 of 61, m 143 of 159, b 30 of 31, t t 133 of 157, dZ 98 of 102, dZ dZ 8 of 8, l dZ 14 of 14, l v 9 of 10, r tS 8 of 10"}
    # and before these consonant groups in most words of lexicon.tsv that have it
    # (pòrto, gròsso, sciòcco, fòglia, colònia, mòrfina, còpia, òcchio, stòria; counted on
    # 2026-12-13 by stressed-o coda, with Festival's phones of the wordfreq ranks read that day)
    - {id: it.q.o_coda_open, vowel: o, becomes: O, coda: ["r t", "s s", "k k", "L L", "n j", "r f", "p j", "k k j", "r j", "ts ts", "l t"],
       source: "lexicon.tsv stressed o open: before r t 49 of 53, s s 46 of 55, k k 34 of 39, L L 29 of 33, n j 28 of 29, r f 30 of 32, p j 19 of 19, k k j 15 of 15, r j 91 of 91, ts ts 12 of 17 (Festival, read ranks: 50/54, 40/47, 14/19, 24/27, 12/12, 1/1, 2/2, 4/4, 23/23, 4/6); l t only 10 of 21 listed (mólto, vólto, ascólto are), but the unlisted -olt- words are the participles of -ògliere, -òlvere (tòlto, accòlto, avvòlto, coinvòlto: standard Italian; Festival 34 of 45 on the read ranks)"}
    - {id: it.q.or_final, vowel: o, becomes: o, last_syllable: true, endings: [or],
       source: "a final -or is close (signor, color, monitor; Festival: 16 of 17 such words)"}
    - {id: it.q.o_final_closed, vowel: o, becomes: O, last_syllable: true, closed_syllable: true,
       source: "a final syllable closed by consonants has an open o (simon, sport, blog; Festival: 120 of 126 such words)"}
# Nouns, adjectives and verbs inflect by the final vowel without moving the stress or changing the
# stem's vowels: a word in no lexicon reads like its listed other form (docs/sources.md#italian-stress: stress and
# e/o quality are lexical). The other number of the same gender is tried first (volte from volta,
# mesi from mese), then the other gender (stessa from stesso), which may be another word (posto, posta).
# The present of a verb in -ere stressed on its stem keeps the infinitive's stem vowel (scéndere
# scéndo scénde, prèndere prèndo: standard Italian conjugation); not one stressed on -ére (vedére).
# The plural of -io is -i (studio studi, episodio episodi), tried before the other gender (seri from
# sèrio, not séra) and some plurals change their spelling or
# consonant: -co -ci (pubblico pubblici, amico amici, greco greci), -ca -che (and the feminine plural
# of -co: pubblico pubbliche), -co -chi, -ga -ghe, -go -ghi, -ga -ghi (collega colleghi), -go -gi
# (psicologo psicologi): standard Italian, Serianni III.
inflection: {a: [e, o, i, ere], e: [a, i, o, ere], i: [o, e, io, a, ere], o: [i, a, e, ere],
             ci: [co], che: [ca, co], chi: [co], ghe: [ga], ghi: [go, ga], gi: [go]}
# The third person plural adds an unstressed -no to the third singular (-are: parla, parlano; aveva,
# avevano) or to the first singular (-ere, -ire: metto, mettono; dico, dicono), stress and vowels kept
# (standard Italian conjugation, Serianni XI): an unlisted word in -ano, -ono reads like its singular
# when that is listed, spelled, or inflected from a listed form, and its lemma is listed (not america,
# whose americano is an adjective stressed on -àno).
# Clitic pronouns join an infinitive that has lost its final e, without moving its stress (èssere
# èsserci, méttere méttersi, fare farlo: Serianni VII.70): a word of infinitive-without-e + clitic
# reads like the infinitive truncated (esser, from the listed essere).
suffixes:
  - {id: it.sfx.plural_3, endings: ["no"], after: [a, o], lemma: [are, ere, ire],
     source: "verb third person plural = singular + unstressed -no (standard Italian conjugation)"}
  - {id: it.sfx.enclitic, endings: [ci, si, ne, lo, la, li, le, mi, ti, vi, gli], after: [r], lemma: [re],
     source: "enclitic pronouns after the infinitive (standard Italian: èsserci, méttersi, vedérlo)"}
  - {id: it.sfx.enclitic_2, endings: [sene, mene, tene, cene, vene, selo, sela, seli, sele, melo, mela, meli, mele,
                                     telo, tela, teli, tele, celo, cela, celi, cele, velo, vela, veli, vele],
     after: [r], lemma: [re],
     source: "two enclitic pronouns after the infinitive, the stress kept (andàrsene, prèndersela: standard Italian)"}
# A word in no lexicon is tried in this order as another form of a listed word: inflected (volte), with
# a suffix (parlano), truncated (aver), prefixed (stanotte); then the rules read it alone.
derivations: [inflection, suffixes, apocope, prefixes]
# Prefixes keep the word after them as it is, its stress, e/E, o/O and s (ri-préso, sta-nòtte,
# contro-lèggere: standard Italian word formation, Serianni XV; docs/sources.md#italian-g2p: the s after a
# prefix stays voiceless, risultato).
prefixes: [ri, re, pre, pro, dis, con, com, sotto, sopra, contro, stra, tra, super, anti, auto, inter, sta]
prefix_alike: [[s, z], [ts, dz]]
# Troncamento: after l, m, n, r a word may lose its final e or o and keep its stress (aver from avere,
# buon from buono, signor from signore; standard Italian, Serianni, Grammatica italiana I.74-79).
apocope: {l: [e, o], m: [o], n: [e, o], r: [e, o]}
# Acronyms: a word without a vowel letter (y is none) is read as the names of its letters, each
# stressed: srl èsse èrre èlle, bmw bi èmme vu dóppia (standard Italian; Festival's Italian tokenizer
# does the same, italian_token.scm "Spell_No_Vowel"). The names are Festival's phones for each letter
# (its output for bb, cc, ... zz on 2026-12-13), but j: Festival reads it unstressed dZ e i (English
# "jay"); here it is stressed like every other name.
letter_names:
  without: V
  names: {b: b i1, c: tS i1, d: d i1, f: E1 f f e, g: dZ i1, h: a1 k k a, j: dZ E1 i, k: k a1 p p a,
          l: E1 l l e, m: E1 m m e, n: E1 n n e, p: p i1, q: k u1, r: E1 r r e, s: E1 s s e, t: t i1,
          v: v u1, w: v u1 d o1 p p i a, x: i1 k s, y: i1 p s i l o n, z: dz e1 t a}
  source: "Festival's Italian (voice_lp_diphone) letter names; italian_token.scm spells a token with no vowel letter"
# Exceptions: Festival's output for the common words of tests/data/it_words.txt that the rules above
# get wrong (regenerate: python bench/speech_agreement.py --lexicon tests/data/it_words.txt).
lexicon:
  casa: k a1 s a
  albero: a1 l b e r o
  scena: S E1 n a
  pesce: p e1 S S e
  cielo: tS E1 l o
  gioco: dZ O1 k o
  chiesa: k j E1 z a
  chi: k i
  legna: l e1 J J a
  gnocchi: J O1 k k i
  foglia: f O1 L L a
  rosa: r O1 z a
  zucchero: ts u1 k k e r o
  zia: ts i1 a
  zero: dz E1 r o
  questo: k w e1 s t o
  piede: p j E1 d e
  ieri: j E1 r i
  storia: s t O1 r j a
  anfora: a1 nf f o r a
  così: k o s i1
  no: n O1
  io: i1 o
  lui: l u1 i
  lei: l E1 i
  mio: m i1 o
  tuo: t u1 o
  suo: s u1 o
  nostro: n O1 s t r o
  vostro: v O1 s t r o
  essere: E1 s s e r e
  leggere: l e dZ dZ E1 r e
  scrivere: s k r i1 v e r e
  chiudere: k j u1 d e r e
  credere: k r e1 d e r e
  prendere: p r E1 n d e r e
  mettere: m e1 t t e r e
  correre: k o1 r r e r e
  telefono: t e l E1 f o n o
  macchina: m a1 k k i n a
  notte: n O1 t t e
  mese: m e1 s e
  momento: m o m e1 n t o
  volta: v O1 l t a
  cosa: k O1 s a
  donna: d O1 n n a
  nonno: n O1 n n o
  nonna: n O1 n n a
  negozio: n e g O1 ts ts j o
  treno: t r E1 n o
  aereo: a E1 r e o
  porta: p O1 r t a
  tavolo: t a1 v o l o
  letto: l E1 t t o
  camera: k a1 m e r a
  parola: p a r O1 l a
  problema: p r o b l E1 m a
  idea: i d E1 a
  musica: m u1 z i k a
  verde: v e1 r d e
  azzurro: a dz dz u1 r r o
  piccolo: p i1 k k o l o
  giovane: dZ o1 v a n e
  freddo: f r e1 d d o
  facile: f a1 tS i l e
  difficile: d i f f i1 tS i l e
  oggi: O1 dZ dZ i
  subito: s u1 b i t o
  poco: p O1 k o
  troppo: t r O1 p p o
  bene: b E1 n e
  insieme: i n s j E1 m e
  # function words with a close e in a closed syllable (standard Italian, DOP: déllo, quéllo; Festival
  # agrees); their other forms (della, nelle, quelli...) follow by `inflection`
  dello: d e1 l l o
  nello: n e1 l l o
  quello: k w e1 l l o
  # and their forms before a consonant (dél, quél, cól: DOP; Festival agrees), which the closed final
  # syllable would otherwise open (it.q.e_closed, it.q.o_final_closed)
  del: d e1 l
  quel: k w e1 l
  col: k o1 l
  # ci elided before e (c'è, c'era: standard Italian; Festival tS E1): the text splits it from the next word
  c: tS
  # and before a vowel, which it.q.e_hiatus, it.q.o_hiatus would open (déi, néi, quéi, vói, cói: DOP;
  # Festival agrees)
  dei: d e1 i
  nei: n e1 i
  quei: k w e1 i
  voi: v o1 i
  coi: k o1 i
  # function words whose neighbours by inflection or troncamento are other words (coma, lori, cono)
  come: k o1 m e
  loro: l o1 r o
  con: k o1 n
  # chiudere's participle keeps the voiceless s of chiuso in all its forms (standard Italian, DOP:
  # chiùso [s]; Festival agrees; gruut writes chiusa, chiusura with z)
  chiusa: k j u1 s a
  chiusura: k j u s u1 r a
  # monosyllables with an open vowel (standard Italian, DOP: bèl, bèh)
  bel: b E1 l
  beh: b E1
# Words whose stress, e/E, o/O or hiatus the rules cannot know and no lexicon here lists (mostly verb
# forms: lexicons list the infinitive), written as Italian dictionaries print them: the stressed vowel
# with its accent, è ò open, é ó close (the marking of DOP, the RAI's Dizionario d'ortografia e di
# pronunzia). Written by hand from the standard pronunciation, not copied from Festival and not
# checked entry by entry against DOP (not reachable here): where Festival departs from the standard
# (sóno, córso: Festival s O1 n o, k O1 r s o) the standard stays. Where the standard allows both
# qualities the choice is said. A monosyllable cannot be marked: it goes in `lexicon`. Ranks 1501-2400
# and 2701-3000 of the frequent words were reviewed this way: moue's output read against the standard
# (`moue phonemes --why` shows where each word's phones come from).
spellings:
  essere: [sóno, sèi, siàmo, siète, èro, èri, èra, eravàmo, eravàte, èrano, sarèi, sarésti, sarèbbe,
           sarémmo, saréste, sarèbbero, sìa, sìano, siàte, fóssi, fósse, fóssimo, fóste, fóssero, fùrono,
           stàto, stàta, stàti, stàte, essèndo]
  avere: [abbiàmo, avéte, hànno, avévo, avévi, avéva, avevàmo, avevàte, avévano, avrèi, avrésti, avrèbbe,
          avrémmo, avréste, avrèbbero, àbbia, àbbiano, abbiàte, avéssi, avésse, avéssimo, avéssero, èbbi,
          èbbe, èbbero, avùto, avèndo]
  fare: [fàccio, facciàmo, fànno, facévo, facéva, facévano, farèi, farèbbe, farèbbero, fàccia, fàcciano,
         facéssi, facésse, facéssero, féci, féce, fécero, fàtto, fàtta, fàtti, fàtte, facèndo]
  dire: [dìco, dìci, dìce, diciàmo, dìcono, dicévo, dicéva, dicévano, dirèi, dirèbbe, dìca, dìcano,
         dicésse, dìssi, dìsse, dìssero, détto, détta, détti, détte, dicèndo]
  potere: [pòsso, puòi, possiàmo, potéte, pòssono, potévo, potéva, potévano, potrèi, potrésti, potrèbbe,
           potrémmo, potréste, potrèbbero, pòssa, pòssano, potéssi, potésse, potéssero, potùto]
  volere: [vòglio, vuòi, vuòle, vogliàmo, voléte, vògliono, volévo, voléva, volévano, vorrèi, vorrésti,
           vorrèbbe, vorrémmo, vorrèbbero, vòglia, vògliano, voléssi, volésse, vòlle, vòllero, volùto]
  # dovere: both dévo and dèvo are standard (dictionaries give both); the open one is written here
  dovere: [dèvo, dèvi, dève, dobbiàmo, dovéte, dèvono, dèbbo, dèbba, dèbbano, dovévo, dovéva, dovévano,
           dovrèi, dovrésti, dovrèbbe, dovrémmo, dovrèbbero, dovéssi, dovésse, dovéssero, dovùto]
  sapere: [sappiàmo, sapéte, sànno, sapévo, sapéva, sapévano, saprèi, saprèbbe, sàppia, sàppiano, sapéssi,
           sapésse, sèppi, sèppe, sèppero, sapùto]
  stare: [stiàmo, stànno, stàvo, stàva, stàvano, starèi, starèbbe, stìa, stìano, stéssi, stésse,
          stéssero, stètti, stètte, stèttero]
  andare: [vàdo, andiàmo, vànno, andàvo, andàva, andàvano, andrèi, andrèbbe, vàda, vàdano, andàto]
  venire: [vèngo, vièni, viène, veniàmo, vèngono, venìvo, venìva, verrèi, verrèbbe, vènga, vèngano,
           vénni, vénne, vénnero, venùto]
  vedere: [védo, védi, véde, vediàmo, védono, vedévo, vedéva, vedrèi, vedrèbbe, véda, védano, vìdi, vìde,
           vìdero]
  dare: [diàmo, dànno, dàvo, dàva, darèi, darèbbe, dìa, dìano, déssi, désse, déssero, dièdi, diède,
         dièdero]
  uscire: [èsco, èsci, èsce, èscono, èsca]
  tenere: [tèngo, tièni, tiène, tèngono, tènga, ténni, ténne, tenùto]
  mettere: [métto, métti, métte, méttono, métta, mìsi, mìse, mìsero, mésso, méssa, méssi, mésse]
  prendere: [prèndo, prèndi, prènde, prèndono, prènda, prési, prése, présero]
  credere: [crédo, crédi, créde, crédono, créda]
  chiedere: [chièdo, chièdi, chiède, chièdono, chièda, chièsi, chièse, chièsto, chièsta]
  conoscere: [conósco, conósci, conósce, conóscono, conósca]
  scegliere: [scélgo, scégli, scéglie, scélgono, scélga, scélse, scélto, scélta, scélti, scélte]
  rispondere: [rispóndo, rispóndi, rispónde, rispóndono, rispóse, rispósto]
  rompere: [rómpo, rómpe, rótto, rótta, rótti, rótte]
  morire: [muòio, muòri, muòre, muòiono, mòrto, mòrta, mòrti, mòrte]
  trovare: [tròvo, tròvi, tròva, tròvano, tròvino]
  pensare: [pènsi, pènsa, pènsano]
  sentire: [sènto, sènti, sènte, sèntono, sènta]
  tornare: [tórno, tórni, tórna, tórnano]
  sembrare: [sémbro, sémbri, sémbra, sémbrano]
  cercare: [cérco, cérchi, cérca, cércano]
  entrare: [éntro, éntri, éntra, éntrano]
  sperare: [spèro, spèri, spèra, spèrano]
  pregare: [prègo, prèghi, prèga, prègano]
  succedere: [succède, succèdono, succèsso, succèssa]
  ricordare: [ricòrdo, ricòrdi, ricòrda, ricòrdano]
  significare: [signìfica, signìficano]
  dormire: [dòrmo, dòrme, dòrmono]
  occupare: [òccupo, òccupi, òccupa, òccupano]
  provocare: [pròvoco, pròvochi, pròvoca, pròvocano]
  rinnovare: [rinnòvo, rinnòvi, rinnòva, rinnòvano]
  escludere: [esclùdere]
  avvenire, divenire: [avvénne, divénne]
  necessitare: [necèssita, necèssitano]
  seguire: [séguo, ségui, ségue, séguono, ségua]
  porre: [pórre]
  offrire: [òffro, òffre, òffrono]
  # function words, adverbs, names; and gruut entries that split a diphthong the standard keeps
  # (suoi: gruut s u O1 i, standard /ˈswɔi/)
  function words: [colùi, costùi, altrùi, pòi, ancóra, pròprio, pròpria, pròpri, pròprie, alcùno, alcùna, alcùni, alcùne,
                   qualsìasi, suòi, tuòi, mièi, vuòi, diètro, sótto, gliéne, costóro, colóro]
  # nouns and adjectives whose lexicon.tsv entry (or the rules) differ from the standard's stress, e/o
  # or s (arèna, crèma, tèsto, icòna: open; férmo, dispósto, gelóso [s]: close; by the dictionary's
  # marking as this file's notes say, not checked against DOP itself)
  nouns and adjectives: [fòto, òcchio, òcchi, pòchi, pòche, pósto, pósti, sòlito, sòlita, sòliti, sòlite,
                         lèttera, lèttere, vìdeo, lìnea, uòmini, scuòla, scuòle, luògo, luòghi, èuro,
                         euròpa, europèo, europèa, europèi, apèrto, apèrta, apèrti, apèrte, còppia,
                         còppie, perìcolo, perìcoli, nómi, madònna, madònne, mòto, hotèl, raccòlto,
                         raccòlta, raccòlti, raccòlte, assemblèa, assemblèe, corrètto, corrètta, corrètti,
                         corrètte, òvest, àutobus, bigliétto, bigliétti, attènto, attènta, attènti,
                         attènte, ìlare, zàgare, medésimo, medésima, medésimi, medésime, pòrco, pòrci,
                         spòrco, spòrca, spòrchi, spòrche, consòrzio, ròcca, càlcolo, càlcoli, fòro, nòno,
                         romàntico, romàntica, romàntici, romàntiche, meraviglióso, meravigliósa,
                         meravigliósi, meraviglióse, portàtile, portàtili, dìsputa, dìspute, tèssera,
                         tèssere, època, èpoche, fièra, fière, ricètta, ricètte, enórme, enórmi, immigràto,
                         immigràta, immigràti, immigràte, connèsso, connèssa, connèssi, connèsse,
                         arèna, arène, baròcco, baròcca, baròcchi, baròcche, crèma, crème, discrèto,
                         discrèta, discrèti, discrète, dispósto, dispósta, dispósti, dispóste, férmo, férma,
                         férmi, férme, icòna, icòne, parallèlo, parallèla, parallèli, parallèle, tèsto,
                         tèsti, gelóso, gelósa, gelósi, gelóse, orgoglióso, orgogliósa, orgogliósi,
                         orgoglióse, senatóre, senatóri, macèrie]
  names: [carmèlo, carmèla, enrìco, giòrgio, milàno, nàpoli, marìa, màrio, francésco, pàolo, parìgi, antònio, luìgi, àfrica, michèle, stèfano,
          turchìa, dàvide, màntova, tàranto, ùdine, rìmini, bèrgamo, àncona, ìmola, càlabria, perùgia,
          sàssari, òtranto, pavìa, cèsare, mònica, raffaèle, maròcco, giròlamo, apòllo, viènna, róma, valèria]
durations:
  source: "inherent = mean phone durations of festlex-ifd ifd_diph_ds_dur.scm (docs/sources.md#festival-italian-durations); MIN = 0.45 INH (Klatt, docs/sources.md#durations); pauses as Festival inserts them (docs/sources.md#festival, observed: 0.3 s initial and after a comma, 0.4 s at a full stop and at the end)"
  inherent: {a: 64, a1: 102, e: 63, e1: 65, E: 63, E1: 83, i: 60, i1: 69, o: 67, o1: 81, O: 67, O1: 101,
             u: 61, u1: 87, j: 53, w: 39, p: 78, t: 80, k: 87, b: 66, d: 69, g: 66, f: 88, s: 81, S: 80,
             v: 55, z: 74, Z: 74, ts: 74, tS: 101, dz: 74, dZ: 92, m: 54, n: 53, J: 46, nf: 48, ng: 72,
             l: 44, L: 43, r: 42}
  minimum_ratio: 0.45
  factors:
    - {id: it.dur.phrase_final_vowel, when: {type: vowel, phrase_final: true}, factor: 1.2,
       source: "clause-final lengthening (Klatt 140%, docs/sources.md#durations), reduced because the means already include final tokens"}
  pauses: {",": 300, ";": 300, ":": 300, ".": 400, "!": 400, "?": 400}
  initial_pause: 300
  final_pause: 400

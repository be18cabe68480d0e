# yaml-language-server: $schema=../../schemas/symbols.schema.json
# Other alphabets -> Festival Italian SAMPA, for timing files from aligners and other tools.
provenance:
  kind: published
  source: "docs/sources.md#italian-sampa (Italian SAMPA, IFD convention and standard SAMPA) and docs/sources.md#greta-lipdata (Greta LipData names)"
alphabets:
  greta:
    description: "Symbols of Greta's LipData.xml / lip model (Phoneme.java)"
    map: {SS: S, a1: a1, pause: "#"}
  sampa:
    description: "Standard SAMPA for Italian (Wiktionnaire annex): F = labiodental nasal, N = velar nasal"
    map: {F: nf, N: ng, "_": "#"}
  ipa:
    description: "(with espeak-ng's ʊ ɪ (unstressed u i in loans) and its one-event geminate ss) IPA (as written by the Montreal Forced Aligner's Italian models and by espeak-ng --ipa)"
    map: {"ɛ": E, "ɔ": O, "ʃ": S, "ʒ": Z, "tʃ": tS, "dʒ": dZ, "ɲ": J, "ŋ": ng, "ɱ": nf, "ʎ": L, "ɡ": g,
          "ts": ts, "dz": dz, "ˈa": a1, "ˈe": e1, "ˈɛ": E1, "ˈi": i1, "ˈo": o1, "ˈɔ": O1, "ˈu": u1,
          "aː": a1, "eː": e1, "ɛː": E1, "iː": i1, "oː": o1, "ɔː": O1, "uː": u1, "r": r, "ɾ": r,
          "ʊ": u, "ɪ": i, "ss": [s, s]}

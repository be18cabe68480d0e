file: rules/it/speech.yaml
old: "  - {id: it.g2p.sch,"
new: "  - {id: it.g2p.h_first, in: h, out: []}\n  - {id: it.g2p.sch,"
exit: 0
expected: |
  rules/en/language.yaml:93:1: W104 12 symbols have no viseme targets of their own and use these fallbacks: em->m, th->d, dh->d, dx->d, zh->sh, jh->ch, ng->g, en->n, nx->n, el->l, hh->g, hv->g
  rules/it/language.yaml:81:1: W104 11 symbols have no viseme targets of their own and use these fallbacks: E->e, O->o, j->d, Z->S, ts->t, dz->d, dZ->tS, J->n, ng->g, nf->f, L->l
  rules/it/speech.yaml:74:5: W103 rule 'it.g2p.h' is shadowed by rule 'it.g2p.h_first' (same letters, and its contexts match whenever this one's do)

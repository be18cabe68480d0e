file: rules/it/language.yaml
old: "  bilabial: [p, b, m]"
new: "  dental: [t, d]\n  bilabial: [p, b, m]"
exit: 0
expected: |
  rules/en/language.yaml:93:1: W104 12 symbols have no viseme targets of their own and use these fallbacks: em->m, th->d, dh->d, dx->d, zh->sh, jh->ch, ng->g, en->n, nx->n, el->l, hh->g, hv->g
  rules/it/language.yaml:52:3: W101 class 'dental' is never used
  rules/it/language.yaml:82:1: W104 11 symbols have no viseme targets of their own and use these fallbacks: E->e, O->o, j->d, Z->S, ts->t, dz->d, dZ->tS, J->n, ng->g, nf->f, L->l

file: rules/it/correlation.yaml
old: "  - id: it.corr.bilabial_compression"
new: "  - id: it.corr.bilabial_closure"
exit: 0
expected: |
  rules/en/language.yaml:93:1: W104 12 symbols have no viseme targets of their own and use these fallbacks: em->m, th->d, dh->d, dx->d, zh->sh, jh->ch, ng->g, en->n, nx->n, el->l, hh->g, hv->g
  rules/it/correlation.yaml:14:9: W102 duplicate rule id 'it.corr.bilabial_closure' (first at rules/it/correlation.yaml:9)
  rules/it/language.yaml:81:1: W104 11 symbols have no viseme targets of their own and use these fallbacks: E->e, O->o, j->d, Z->S, ts->t, dz->d, dZ->tS, J->n, ng->g, nf->f, L->l

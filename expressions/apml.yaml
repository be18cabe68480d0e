# yaml-language-server: $schema=../schemas/apml.schema.json
# Which APML tag and attribute value selects which meaning of the expression library (paper §5:
# "the Greta engine looks up in a library of expression to instantiate this meaning").
provenance:
  kind: published
  source: "APML (De Carolis et al. 2004; formats.md §6.1-6.2: Festival and IFD dialects; Greta's open affect names); meanings named as in Greta facelibrary.xml"
meanings:
  - {tag: theme, attribute: affect}            # affect="anger": the value names the meaning
  - {tag: rheme, attribute: affect}
  - {tag: performative, attribute: affect}
  - {tag: emphasis, attribute: affect}
  - {tag: affective, attribute: type}
  - tag: performative
    attribute: type
    values: {greet: greet, suggest: suggest, agree: agree, propose: propose, praise: praise, warn: warn,
             incite: incite, disagree: disagree, question: question, ask: question, inform: null,
             paraphrase: null, implore: null, order: null, approve: agree, recognize: null,
             criticize: disagree, accept: agree, advice: suggest, confirm: certain, refuse: disagree,
             request: null, announce: null, beg: null}
  - {tag: performative, attribute: certainty, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  - {tag: theme, attribute: certainty, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  - {tag: rheme, attribute: certainty, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  - {tag: certainty, attribute: type, values: {certain: certain, uncertain: uncertain, certainlynot: disagree}}
  - {tag: emphasis, meaning: emphasis}

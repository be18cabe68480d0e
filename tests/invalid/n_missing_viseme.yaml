file: rules/it/language.yaml
old: "  nf: f          # labiodental nasal: lower lip under the teeth, as f\n"
new: ""
exit: 1
expected: |
  visemes/it/anger.yaml:14:5: KB027 'E1' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:159:5: KB027 'O1' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:304:5: KB027 'a' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:449:5: KB027 'a1' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:594:5: KB027 'e' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:739:5: KB027 'e1' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:884:5: KB027 'i' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:1029:5: KB027 'i1' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:1174:5: KB027 'o' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:1319:5: KB027 'o1' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:1464:5: KB027 'u' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:1609:5: KB027 'u1' has no targets in context 'nf' and no fallback declared
  visemes/it/anger.yaml:1754:3: KB027 no consonant targets for 'nf' and no fallback declared
  visemes/it/disgust.yaml:14:5: KB027 'E1' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:159:5: KB027 'O1' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:304:5: KB027 'a' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:449:5: KB027 'a1' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:594:5: KB027 'e' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:739:5: KB027 'e1' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:884:5: KB027 'i' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:1029:5: KB027 'i1' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:1174:5: KB027 'o' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:1319:5: KB027 'o1' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:1464:5: KB027 'u' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:1609:5: KB027 'u1' has no targets in context 'nf' and no fallback declared
  visemes/it/disgust.yaml:1754:3: KB027 no consonant targets for 'nf' and no fallback declared
  visemes/it/fear.yaml:14:5: KB027 'E1' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:159:5: KB027 'O1' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:304:5: KB027 'a' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:449:5: KB027 'a1' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:594:5: KB027 'e' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:739:5: KB027 'e1' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:884:5: KB027 'i' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:1029:5: KB027 'i1' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:1174:5: KB027 'o' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:1319:5: KB027 'o1' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:1464:5: KB027 'u' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:1609:5: KB027 'u1' has no targets in context 'nf' and no fallback declared
  visemes/it/fear.yaml:1754:3: KB027 no consonant targets for 'nf' and no fallback declared
  visemes/it/joy.yaml:14:5: KB027 'E1' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:159:5: KB027 'O1' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:304:5: KB027 'a' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:449:5: KB027 'a1' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:594:5: KB027 'e' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:739:5: KB027 'e1' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:884:5: KB027 'i' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:1029:5: KB027 'i1' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:1174:5: KB027 'o' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:1319:5: KB027 'o1' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:1464:5: KB027 'u' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:1609:5: KB027 'u1' has no targets in context 'nf' and no fallback declared
  visemes/it/joy.yaml:1754:3: KB027 no consonant targets for 'nf' and no fallback declared
  visemes/it/neutral.yaml:14:5: KB027 'E1' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:159:5: KB027 'O1' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:304:5: KB027 'a' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:449:5: KB027 'a1' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:594:5: KB027 'e' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:739:5: KB027 'e1' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:884:5: KB027 'i' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:1029:5: KB027 'i1' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:1174:5: KB027 'o' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:1319:5: KB027 'o1' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:1464:5: KB027 'u' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:1609:5: KB027 'u1' has no targets in context 'nf' and no fallback declared
  visemes/it/neutral.yaml:1754:3: KB027 no consonant targets for 'nf' and no fallback declared
  visemes/it/sadness.yaml:14:5: KB027 'E1' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:159:5: KB027 'O1' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:304:5: KB027 'a' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:449:5: KB027 'a1' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:594:5: KB027 'e' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:739:5: KB027 'e1' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:884:5: KB027 'i' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:1029:5: KB027 'i1' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:1174:5: KB027 'o' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:1319:5: KB027 'o1' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:1464:5: KB027 'u' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:1609:5: KB027 'u1' has no targets in context 'nf' and no fallback declared
  visemes/it/sadness.yaml:1754:3: KB027 no consonant targets for 'nf' and no fallback declared
  visemes/it/surprise.yaml:14:5: KB027 'E1' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:159:5: KB027 'O1' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:304:5: KB027 'a' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:449:5: KB027 'a1' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:594:5: KB027 'e' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:739:5: KB027 'e1' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:884:5: KB027 'i' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:1029:5: KB027 'i1' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:1174:5: KB027 'o' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:1319:5: KB027 'o1' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:1464:5: KB027 'u' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:1609:5: KB027 'u1' has no targets in context 'nf' and no fallback declared
  visemes/it/surprise.yaml:1754:3: KB027 no consonant targets for 'nf' and no fallback declared

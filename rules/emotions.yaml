# yaml-language-server: $schema=../schemas/emotions.schema.json
# Emotion model (paper §7): each emotion is a 7x7 matrix, rows = the seven recorded emotions, columns =
# the lip parameters; a value is the dependence of that parameter on that recorded emotion. A target is
# the per-parameter interpolation among the emotion tables with a non-zero weight (columns are
# normalised to sum 1). A recorded emotion has 1 in its own row.
provenance:
  kind: published
  source: "paper §7 and Table 1 (mild-joy); pure emotions by definition (§7: 'the seven emotions have all 1 in the row corresponding to the emotion itself')"
recorded: [neutral, joy, surprise, fear, anger, disgust, sadness]
# The lips follow an emotion's intensity up to 2: beyond the pure emotion (1) its displacement from
# neutral grows on (paper §5's example uses 1.5), but extrapolated much further the targets leave the
# measured range (joy at 5 closed /'aba/'s /a/, at 10 the lips crossed with the jaw shut). A larger
# intensity is taken as 2 for the lips, with a located warning.
intensity_max:
  value: 2.0
  source: "proposed: twice the recorded emotion; joy at 2 still opens /'aba/'s /a/ (bench/composition.py)"
emotions:
  neutral:
    matrix:
      neutral:  {ULH: 1, LLH: 1, JAW: 1, LW: 1, UP: 1, LP: 1, CR: 1}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  joy:
    matrix:
      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      joy:      {ULH: 1, LLH: 1, JAW: 1, LW: 1, UP: 1, LP: 1, CR: 1}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  surprise:
    matrix:
      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 1, LLH: 1, JAW: 1, LW: 1, UP: 1, LP: 1, CR: 1}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  fear:
    tension: strong
    matrix:
      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 1, LLH: 1, JAW: 1, LW: 1, UP: 1, LP: 1, CR: 1}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  anger:
    tension: strong
    matrix:
      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 1, LLH: 1, JAW: 1, LW: 1, UP: 1, LP: 1, CR: 1}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  disgust:
    matrix:
      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 1, LLH: 1, JAW: 1, LW: 1, UP: 1, LP: 1, CR: 1}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  sadness:
    articulation: hypo
    matrix:
      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 1, LLH: 1, JAW: 1, LW: 1, UP: 1, LP: 1, CR: 1}
  mild-joy:
    comment: "Paper Table 1, exactly: lip opening from joy, width/protrusion/corners mostly from joy"
    source: "paper §7, Table 1"
    matrix:
      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0.2, UP: 0.1, LP: 0.1, CR: 0.2}
      joy:      {ULH: 1, LLH: 1, JAW: 1, LW: 0.8, UP: 0.9, LP: 0.9, CR: 0.8}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  mild-sadness:
    comment: "half way between neutral and sadness on every parameter (derived by the rule of Table 1, uniform weight 0.5)"
    source: "paper §7 (matrix form); weights proposed"
    matrix:
      neutral:  {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
  mild-anger:
    comment: "half way between neutral and anger on every parameter (derived by the rule of Table 1, uniform weight 0.5)"
    source: "paper §7 (matrix form); weights proposed"
    matrix:
      neutral:  {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  mild-fear:
    comment: "half way between neutral and fear on every parameter (derived by the rule of Table 1, uniform weight 0.5)"
    source: "paper §7 (matrix form); weights proposed"
    matrix:
      neutral:  {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  mild-surprise:
    comment: "half way between neutral and surprise on every parameter (derived by the rule of Table 1, uniform weight 0.5)"
    source: "paper §7 (matrix form); weights proposed"
    matrix:
      neutral:  {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
  mild-disgust:
    comment: "half way between neutral and disgust on every parameter (derived by the rule of Table 1, uniform weight 0.5)"
    source: "paper §7 (matrix form); weights proposed"
    matrix:
      neutral:  {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      joy:      {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      surprise: {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      fear:     {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      anger:    {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
      disgust:  {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.5, UP: 0.5, LP: 0.5, CR: 0.5}
      sadness:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}
# Intensity is continuous (paper §5 "intensity"; §7: Table 1 is one point of it): an emotion at
# intensity x has the lip weights interpolated between neutral (0), its blend at `at`, and the pure
# emotion (1); above 1 the line neutral -> pure goes on (the paper's Fig. 4 anger at 1.5). The paper
# names Table 1 "mild joy" without a number: `at: 0.5` (half way to the full emotion) is proposed here.
intensity_blends:
  joy: [{at: 0.5, emotion: mild-joy, source: "paper Table 1 'mild joy'; at 0.5 proposed"}]
  sadness: [{at: 0.5, emotion: mild-sadness}]
  anger: [{at: 0.5, emotion: mild-anger}]
  fear: [{at: 0.5, emotion: mild-fear}]
  surprise: [{at: 0.5, emotion: mild-surprise}]
  disgust: [{at: 0.5, emotion: mild-disgust}]

<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile></soundFile>
    <duration>2.44</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.34">X</mouthCue>
    <mouthCue start="0.34" end="0.45">D</mouthCue>
    <mouthCue start="0.45" end="0.50">A</mouthCue>
    <mouthCue start="0.50" end="0.60">D</mouthCue>
    <mouthCue start="0.60" end="0.71">A</mouthCue>
    <mouthCue start="0.71" end="0.77">C</mouthCue>
    <mouthCue start="0.77" end="0.83">A</mouthCue>
    <mouthCue start="0.83" end="0.91">E</mouthCue>
    <mouthCue start="0.91" end="1.11">B</mouthCue>
    <mouthCue start="1.11" end="1.18">D</mouthCue>
    <mouthCue start="1.18" end="1.38">B</mouthCue>
    <mouthCue start="1.38" end="1.42">F</mouthCue>
    <mouthCue start="1.42" end="1.63">D</mouthCue>
    <mouthCue start="1.63" end="1.70">E</mouthCue>
    <mouthCue start="1.70" end="1.76">A</mouthCue>
    <mouthCue start="1.76" end="1.93">C</mouthCue>
    <mouthCue start="1.93" end="2.01">E</mouthCue>
    <mouthCue start="2.01" end="2.44">X</mouthCue>
  </mouthCues>
</rhubarbResult>

robot: rob\u00f4t
description: "cinq barres \u2014 \U0001F916 µ ∑ é"
plane: [0, 0, 1]
parameters: {l: 0.5, λ: 0.2, "m\x00": 1}
platform: {kind: point}
legs:
  - name: jambe1
    base: [0, 0, 0]
    elements:
      - {name: p1, type: bar, length: λ, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: bras₁, type: bar, length: l, joint: {kind: révolute, axis: [0, 0, 1]}}
  - name: "jambe\t2"
    base: [0.2, 0, 0]
    elements:
      - {name: p2, type: bar, length: l·2, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}

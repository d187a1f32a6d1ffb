%YAML 1.2
%TAG !k! tag:kedyn,2024:
---
robot: !!str r
plane: &n [0, 0, 1]
parameters: &p {l: !!float 0.5, m: 1e-1}
platform: {kind: !k!kind point, mass: m}
legs:
  - name: leg1
    base: !!seq [0, 0, 0]
    elements:
      - &p1 {name: p1, type: bar, length: l, joint: &rev {kind: revolute, axis: *n}, actuator: {mobility: joint}}
      - {<<: *p1, name: a1}
  - name: leg2
    base: [0.2, 0, 0]
    elements:
      - ? name
        : p2
        type: >-
          bar
        length: |
          l
        joint: {<<: *rev}
        actuator: {mobility: joint}
      - *p1
...
---
robot: second_document

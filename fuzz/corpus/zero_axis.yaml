robot: r
parameters: {l: 0.5, a: 0}
platform: {kind: translating, mass: 1}
legs:
  - name: leg1
    base: [0, 0, 0]
    attach: [0, 0, 0]
    tip: {kind: revolute, axis: [0, 0, 0.0]}
    elements:
      - {name: p1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 0]}, actuator: {mobility: joint}}
      - {name: a1, type: bar, length: l, joint: {kind: revolute, axis: [a, 0, 1]}}
  - name: leg2
    base: [0, 0, 0]
    elements:
      - {name: s2, type: telescopic, joint: {kind: fixed, direction: [1e-200, 0, 0]}, actuator: {mobility: d}}
      - {name: b2, type: bar, length: l, joint: {kind: revolute, axis: [3, 4, 0]}}

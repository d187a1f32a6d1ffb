robot: r
plane: [0, 0, 1]
parameters: {l: 0.5, 2x: 1, I: 3, kedyn_literal_0_: 1, class: 2, sqrt: 1, l: 0.6}
platform: {kind: point, mass: mE}
legs:
  - name: leg1
    base: [x0, 0, 0]
    elements:
      - {name: p1, type: bar, length: l + q, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint, viscous: fv}}
      - {name: a1, type: bar, length: Euler*l, joint: {kind: revolute, axis: [0, 0, 1]}}
  - name: leg2
    base: [0.2, 0, 0]
    elements:
      - {name: p2, type: bar, length: 1e-4l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}

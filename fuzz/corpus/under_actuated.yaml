robot: lazy
plane: [0, 1, 0]
parameters: {l: 0.5}
platform: {kind: point, mass: 1}
legs:
  - name: leg1
    base: [0, 0, 0]
    elements:
      - {name: p1, type: bar, length: l, joint: {kind: revolute, axis: [0, 1, 0]}, actuator: {mobility: joint}}
      - {name: a1, type: bar, length: l, joint: {kind: revolute}}
      - {name: c1, type: bar, length: l, joint: {kind: revolute}}
  - name: leg2
    base: [0.2, 0, 0]
    elements:
      - {name: p2, type: bar, length: l, joint: {kind: spherical}}
      - {name: a2, type: telescopic, joint: {kind: universal}}

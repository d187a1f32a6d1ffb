robot: r
plane: [0, 0, 1]
parameters: {l: 0.5, m: 0.1}
platform: {kind: point, mass: (m+1)^8000, joint: {viscous: 0.001}}
home: {p: [0.1, 0.6, 0]}
legs:
  - name: leg1
    base: [0, 0, 0]
    elements:
      - {name: p1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint, coulomb: 0.02}, parts: [{mass: m, com: l/2}]}
      - {name: a1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}
  - name: leg2
    base: [0.2, 0, 0]
    elements:
      - {name: p2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}

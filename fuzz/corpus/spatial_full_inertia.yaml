robot: rrr3s
gravity: [0, 0, -9.81]
plane: [0, 0, -1]
parameters: {l: 0.2, m: 0.4, IP: 1.5e-3, Ixy: 1e-4}
platform: {kind: spatial, mass: 0.5, inertia: [[IP, Ixy, 0], [Ixy, IP, 0], [0, 0, IP]]}
home: {p: [0, 0, 0], R: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}
legs:
  - name: leg1
    base: [0, 0.3, 0]
    attach: [0, 0.05, 0]
    tip: {kind: revolute, axis: [0, 0, 1], viscous: 0.002}
    elements:
      - {name: p1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint},
         parts: [{mass: m, com: [l/2, 0.01, -0.02], inertia: [[1e-3, 0, 1e-5], [0, 2e-3, 0], [1e-5, 0, 3e-3]]}]}
      - {name: a1, type: bar, length: l, joint: {kind: revolute},
         parts: [{mass: m, com: l/2, inertia: [[1, 2, 3], [2, 5, 6], [3, 6, 9]]}]}
  - name: leg2
    base: [-0.26, -0.15, 0]
    attach: [-0.043, -0.025, 0]
    tip: {kind: spherical}
    elements:
      - {name: p2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: l, joint: {kind: universal}, parts: [{mass: m, com: [1, 0, 0]}]}
  - name: leg3
    base: [0.26, -0.15, 0]
    attach: [0.043, -0.025, 0]
    elements:
      - {name: p3, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, -1]}, actuator: {mobility: joint}}
      - {name: a3, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}

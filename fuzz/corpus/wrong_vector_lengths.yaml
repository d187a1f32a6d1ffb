robot: r
gravity: [0, -9.81]
plane: [0, 0, 1, 0]
parameters: {l: 0.5}
platform: {kind: spatial, mass: 1, inertia: [[1, 0], [0, 1, 0], [0, 0, 1]]}
home: {p: [0, 0], R: [[1, 0, 0], [0, 1], [0, 0, 1]]}
legs:
  - name: leg1
    base: [0, 0]
    attach: [0, 0, 0, 0]
    elements:
      - {name: p1, type: bar, length: l, joint: {kind: revolute, axis: [1]}, actuator: {mobility: joint}, parts: [{mass: 1, com: [0.1, 0.0]}]}

robot: class
plane: [0, 0.5, 1]
parameters: {l: -0.5, z: 0, n: nan, e: 1e}
platform: {kind: point, mass: -1, inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], joint: {coulomb: -z}}
legs:
  - name: leg1
    base: [0, 0, 0]
    tip: {kind: spherical}
    elements:
      - {name: p1, type: spindle, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: theta}}
      - {name: a1, type: bar, length: z, joint: {kind: revolute, axis: [1, 0, 0]}, parts: [{at: output, mass: 0, com: 1}]}
      - {name: a2, type: bar, length: 1/z, joint: {kind: hinge}, parts: [{at: middle, mass: I, com: 1+}]}
      - {name: a3, type: bar, length: sqrt(-1), joint: {kind: revolute}, actuator: {mobility: d, viscous: sqrt(l)}}

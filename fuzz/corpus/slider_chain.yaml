robot: sliders
gravity: [0, 0, -9.81]
parameters: {L: 0.31, mc: 0.8, mb: 0.15}
platform: {kind: translating, mass: 0.4}
home: {p: [0, 0, 0]}
legs:
  - name: leg1
    base: [-0.8, 0, 0]
    attach: [-0.03, 0, 0]
    tip: {kind: universal}
    elements:
      - {name: s1, type: telescopic, joint: {kind: fixed, direction: [2, 0, 0], viscous: 1},
         actuator: {mobility: d, coulomb: 1.5}, parts: [{at: output, mass: mc, com: 0}]}
      - {name: s1b, type: telescopic, joint: {kind: fixed, direction: [0, 1, 0]}}
      - {name: b1, type: bar, length: L, joint: {kind: universal},
         parts: [{mass: mb, com: L/2, inertia: {perp: mb*L^2/12}}]}
  - name: leg2
    base: [0, -0.8, 0]
    attach: [0, -0.03, 0]
    elements:
      - {name: b2, type: bar, length: L, joint: {kind: spherical}}
      - {name: s2, type: telescopic, joint: {kind: fixed, direction: [0, 1, 0]}, actuator: {mobility: d}}
  - name: leg3
    base: [0, 0, 0.8]
    attach: [0, 0, 0.03]
    elements:
      - {name: s3, type: telescopic, joint: {kind: fixed, direction: [0, 0, -1]}, actuator: {mobility: d}}
      - {name: b3, type: bar, length: L, joint: {kind: universal, direction: [1, 0, 0]}}

# Orthoglide: three actuated linear axes along x, y and z, each carrying a
# parallelogram leg (lumped into one bar of length L with universal ends) to
# a translating platform. At the isotropic home pose the bars are parallel
# to their axes. Leg length of the Orthoglide prototype (L = 0.31 m).
robot: orthoglide
description: Orthoglide, three orthogonal actuated sliders with parallelogram legs, translating platform
gravity: [0, 0, -g0]
parameters: {g0: 9.81, L: 0.31, mc: 0.80, mb: 0.15, mP: 0.40, mrot: 0.5,
             fv: 2.0, fc: 1.5, fu: 0.001}
platform: {kind: translating, mass: mP}
home: {p: [0, 0, 0]}
legs:
  - name: leg1
    base: [-0.80, 0, 0]
    attach: [-0.03, 0, 0]
    tip: {kind: universal, viscous: fu}
    elements:
      - {name: s1, type: telescopic, joint: {kind: fixed, direction: [1, 0, 0]},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: output, mass: mc, com: 0}]}
      - {name: b1, type: bar, length: L, joint: {kind: universal, viscous: fu},
         parts: [{mass: mb, com: L/2, inertia: {perp: mb*L^2/12}}]}
  - name: leg2
    base: [0, -0.80, 0]
    attach: [0, -0.03, 0]
    tip: {kind: universal, viscous: fu}
    elements:
      - {name: s2, type: telescopic, joint: {kind: fixed, direction: [0, 1, 0]},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: output, mass: mc, com: 0}]}
      - {name: b2, type: bar, length: L, joint: {kind: universal, viscous: fu},
         parts: [{mass: mb, com: L/2, inertia: {perp: mb*L^2/12}}]}
  - name: leg3
    base: [0, 0, 0.80]
    attach: [0, 0, 0.03]
    tip: {kind: universal, viscous: fu}
    elements:
      - {name: s3, type: telescopic, joint: {kind: fixed, direction: [0, 0, -1]},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: output, mass: mc, com: 0}]}
      - {name: b3, type: bar, length: L, joint: {kind: universal, viscous: fu},
         parts: [{mass: mb, com: L/2, inertia: {perp: mb*L^2/12}}]}

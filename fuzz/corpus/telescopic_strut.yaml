robot: strut3
description: >-
  three UPS struts
  on a translating platform
gravity: [0, 0, -9.81]
parameters: {m1: 1.6, c1: 0.2, m2: 0.9, c2: 0.22, mP: 2.0, fv: 15, mrot: 0.3}
platform: {kind: translating, mass: mP}
home: {p: [0, 0, 0.7]}
legs:
  - name: leg1
    base: [0.5, 0, 0]
    attach: [0.2, 0, 0]
    tip: {kind: spherical, viscous: 0.01, coulomb: 0.01}
    elements:
      - {name: s1, type: telescopic, joint: {kind: universal, viscous: 0.01},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv},
         parts: [{at: input, mass: m1, com: c1, inertia: {perp: 0.02}}, {at: output, mass: m2, com: c2}]}
  - name: leg2
    base: [-0.25, 0.433, 0]
    attach: [-0.1, 0.173, 0]
    elements:
      - {name: s2, type: telescopic, joint: {kind: spherical}, actuator: {mobility: d},
         parts: [{at: output, mass: m2, com: c2, inertia: {perp: 0.01, axial: 0.001}}]}
  - name: leg3
    base: [-0.25, -0.433, 0]
    attach: [-0.1, -0.173, 0]
    tip: {kind: universal, axis: [0, 0, 1]}
    elements:
      - {name: s3, type: telescopic, joint: {kind: universal}, actuator: {mobility: d}}

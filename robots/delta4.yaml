# A 4-axis Delta for pick and place: Clavel's three actuated arms (revolutes
# tangent to a base circle of radius 0.2 m, arms lp, each distal parallelogram
# lumped into one rod la with spherical ends) on a translating platform, and a
# fourth motor at the base centre that turns the tool through a telescopic
# splined shaft with a cardan at each end (R-U-P-U-R, the paper's screw
# element). Dimensions and masses of an industrial machine of this kind
# (about 1.1 m working diameter, 1 kg payload class).
robot: delta4
description: 4-axis Delta, three lumped parallelogram legs and a cardan-driven telescopic tool shaft
gravity: [0, 0, -g0]
parameters: {g0: 9.81, lp: 0.35, la: 0.80, mp: 1.20, ma: 0.40, mP: 0.80,
             Irot: 2.5e-3, fv: 0.05, fc: 0.15, fs: 0.002,
             It: 2.0e-4, fvt: 0.002, Im: 1.2e-4, fv4: 0.004, fc4: 0.02, fvs: 0.5,
             m1: 0.35, c1: 0.21, I1p: 5.2e-3, I1a: 4.0e-5,
             m2: 0.25, c2: 0.20, I2p: 3.3e-3, I2a: 1.2e-5}
platform:
  kind: translating
  mass: mP
  tool: {axis: [0, 0, 1], inertia: It, viscous: fvt}
home: {p: [0, 0, -0.70], t: [1, 0, 0], branches: [-1, -1, -1, 1]}  # arms outward
legs:
  - name: leg1
    base: [0.20, 0, 0]
    attach: [0.05, 0, 0]
    tip: {kind: spherical, viscous: fs}
    elements:
      - {name: p1, type: bar, length: lp, joint: {kind: revolute, axis: [0, 1, 0]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: 0.4*lp, inertia: {perp: mp*lp^2/12}}]}
      - {name: a1, type: bar, length: la, joint: {kind: spherical, viscous: fs},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg2
    base: [-0.10, 0.173205080756888, 0]
    attach: [-0.025, 0.0433012701892219, 0]
    tip: {kind: spherical, viscous: fs}
    elements:
      - {name: p2, type: bar, length: lp, joint: {kind: revolute, axis: [-0.866025403784439, -0.5, 0]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: 0.4*lp, inertia: {perp: mp*lp^2/12}}]}
      - {name: a2, type: bar, length: la, joint: {kind: spherical, viscous: fs},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg3
    base: [-0.10, -0.173205080756888, 0]
    attach: [-0.025, -0.0433012701892219, 0]
    tip: {kind: spherical, viscous: fs}
    elements:
      - {name: p3, type: bar, length: lp, joint: {kind: revolute, axis: [0.866025403784439, -0.5, 0]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: 0.4*lp, inertia: {perp: mp*lp^2/12}}]}
      - {name: a3, type: bar, length: la, joint: {kind: spherical, viscous: fs},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg4
    base: [0, 0, -0.02]      # the base cardan's centre, on the motor axis
    attach: [0, 0, 0.03]     # the tool cardan's centre, from p
    tip: {kind: cardan}      # to the tool, in phase with the base cardan
    elements:
      - name: s4
        type: screw          # telescopic and splined: x and d vary, its spin follows from the cardans
        joint: {kind: cardan, axis: [0, 0, 1]}
        actuator: {mobility: joint, rotor_inertia: Im, viscous: fv4, coulomb: fc4}
        slide: {viscous: fvs}
        parts: [{at: input, mass: m1, com: c1, inertia: {perp: I1p, axial: I1a}},
                {at: output, mass: m2, com: c2, inertia: {perp: I2p, axial: I2a}}]

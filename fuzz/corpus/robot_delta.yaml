# Clavel's Delta robot: three actuated revolutes on a base circle of radius
# rb (axes tangent to it, at 0, 120 and 240 degrees), proximal arms of
# length lp, and each distal parallelogram lumped into one rod of length la
# with spherical ends; the platform translates (attach points in the world
# frame, at radius rp). Dimensions of a typical pick-and-place Delta.
robot: delta
description: Clavel Delta, parallelograms lumped into one rod per leg, translating platform
gravity: [0, 0, -g0]
parameters: {g0: 9.81, lp: 0.25, la: 0.60, mp: 0.35, ma: 0.12, mP: 0.30,
             Irot: 3.0e-4, fv: 0.02, fc: 0.05, fs: 0.001}
platform: {kind: translating, mass: mP}
home: {p: [0, 0, -0.45], branches: [-1, -1, -1]}  # arms outward, elbows outside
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

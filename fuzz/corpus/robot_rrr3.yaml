# Planar 3-RRR with a rigid triangular platform, lying flat: the motion is
# in the xy plane and gravity acts along -z, carried by the joints.
# Base revolutes on a circle of radius rb at 90, 210 and 330 degrees are
# actuated; proximal and distal bars of lengths lp and la; the distal bars
# join the platform at radius rp (revolute tips about z).
robot: rrr3
description: planar 3-RRR parallel robot with a rigid platform, lying flat
gravity: [0, 0, -g0]
plane: [0, 0, 1]
parameters: {g0: 9.81, lp: 0.20, la: 0.20, mp: 0.40, ma: 0.25, mP: 0.50, IP: 1.5e-3,
             Irot: 2.0e-4, fv: 0.02, fc: 0.03, fe: 0.002, ft: 0.002}
platform: {kind: spatial, mass: mP, inertia: [[IP, 0, 0], [0, IP, 0], [0, 0, IP]]}
home: {p: [0, 0, 0], R: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
legs:
  - name: leg1
    base: [0, 0.30, 0]
    attach: [0, 0.05, 0]
    tip: {kind: revolute, axis: [0, 0, 1], viscous: ft}
    elements:
      - {name: p1, type: bar, length: lp, joint: {kind: revolute, axis: [0, 0, 1]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: lp/2, inertia: {perp: mp*lp^2/12}}]}
      - {name: a1, type: bar, length: la, joint: {kind: revolute, axis: [0, 0, 1], viscous: fe},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg2
    base: [-0.259807621135332, -0.15, 0]
    attach: [-0.0433012701892219, -0.025, 0]
    tip: {kind: revolute, axis: [0, 0, 1], viscous: ft}
    elements:
      - {name: p2, type: bar, length: lp, joint: {kind: revolute, axis: [0, 0, 1]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: lp/2, inertia: {perp: mp*lp^2/12}}]}
      - {name: a2, type: bar, length: la, joint: {kind: revolute, axis: [0, 0, 1], viscous: fe},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg3
    base: [0.259807621135332, -0.15, 0]
    attach: [0.0433012701892219, -0.025, 0]
    tip: {kind: revolute, axis: [0, 0, 1], viscous: ft}
    elements:
      - {name: p3, type: bar, length: lp, joint: {kind: revolute, axis: [0, 0, 1]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: lp/2, inertia: {perp: mp*lp^2/12}}]}
      - {name: a3, type: bar, length: la, joint: {kind: revolute, axis: [0, 0, 1], viscous: fe},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}

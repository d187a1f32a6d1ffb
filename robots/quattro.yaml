# Quattro-type pick-and-place robot: the H4's four Delta-like legs (see
# h4.yaml) on a parallelogram nacelle, two parallel links 0.05 m apart that
# turn about z, and a tool geared to the links at ratio k = 4, which widens
# the tool's rotation range fourfold.
robot: quattro
description: Parallelogram nacelle (two links) with the tool geared 4:1, four Delta-like legs
gravity: [0, 0, -g0]
parameters: {g0: 9.81, lp: 0.30, la: 0.80, Ln: 0.12, mp: 0.45, ma: 0.20, mpart: 0.25, mc: 0.12, mc2: 0.10,
             It: 2.0e-4, kt: 4, Irot: 6.0e-4, fv: 0.03, fc: 0.08, fs: 0.001, fn: 0.002, fcn: 0.005}
platform:
  kind: nacelle
  axis: [0, 0, 1]
  length: Ln
  parts:
    left:  {mass: mpart}
    right: {mass: mpart}
  links:
    - {mass: mc, inertia: mc*Ln^2/12}
    - {offset: [0, 0.05, 0], mass: mc2, inertia: mc2*Ln^2/12}
  tool: {inertia: It, ratio: kt}
  joint: {viscous: fn, coulomb: fcn}
home: {p: [0, 0, -0.70], x: [0.707106781186548, 0.707106781186548, 0], branches: [-1, -1, -1, -1]}  # arms outward
legs:
  - name: leg1
    base: [0.275, 0, 0]
    part: right
    attach: [0.06, 0, 0]
    tip: {kind: spherical, viscous: fs}
    elements:
      - {name: p1, type: bar, length: lp, joint: {kind: revolute, axis: [0, 1, 0]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: 0.4*lp, inertia: {perp: mp*lp^2/12}}]}
      - {name: a1, type: bar, length: la, joint: {kind: spherical, viscous: fs},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg2
    base: [0, 0.275, 0]
    part: right
    attach: [0, 0.06, 0]
    tip: {kind: spherical, viscous: fs}
    elements:
      - {name: p2, type: bar, length: lp, joint: {kind: revolute, axis: [-1, 0, 0]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: 0.4*lp, inertia: {perp: mp*lp^2/12}}]}
      - {name: a2, type: bar, length: la, joint: {kind: spherical, viscous: fs},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg3
    base: [-0.275, 0, 0]
    part: left
    attach: [-0.06, 0, 0]
    tip: {kind: spherical, viscous: fs}
    elements:
      - {name: p3, type: bar, length: lp, joint: {kind: revolute, axis: [0, -1, 0]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: 0.4*lp, inertia: {perp: mp*lp^2/12}}]}
      - {name: a3, type: bar, length: la, joint: {kind: spherical, viscous: fs},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}
  - name: leg4
    base: [0, -0.275, 0]
    part: left
    attach: [0, -0.06, 0]
    tip: {kind: spherical, viscous: fs}
    elements:
      - {name: p4, type: bar, length: lp, joint: {kind: revolute, axis: [1, 0, 0]},
         actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc},
         parts: [{mass: mp, com: 0.4*lp, inertia: {perp: mp*lp^2/12}}]}
      - {name: a4, type: bar, length: la, joint: {kind: spherical, viscous: fs},
         parts: [{mass: ma, com: la/2, inertia: {perp: ma*la^2/12}}]}

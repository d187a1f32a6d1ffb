# H4-type pick-and-place robot (three translations and a rotation about z):
# four actuated revolutes on a base circle of radius 0.275 m at 0, 90, 180
# and 270 degrees (axes tangent to it), proximal arms of length lp, each
# distal parallelogram lumped into one rod of length la with spherical ends.
# The legs end two on each part of an articulated nacelle: two translating
# parts joined by one central link of length Ln that turns about z and
# carries the tool; at home the link points at 45 degrees, between legs 1
# and 2 (right part) and legs 3 and 4 (left part). Dimensions and masses of
# an industrial 4-axis machine.
robot: h4
description: H4 nacelle with one central link carrying the tool, four Delta-like legs
gravity: [0, 0, -g0]
parameters: {g0: 9.81, lp: 0.30, la: 0.80, Ln: 0.12, mp: 0.45, ma: 0.20, mpart: 0.25, mc: 0.15,
             It: 2.0e-4, Irot: 6.0e-4, fv: 0.03, fc: 0.08, fs: 0.001, fn: 0.002, fcn: 0.005}
platform:
  kind: nacelle
  axis: [0, 0, 1]
  length: Ln
  parts:
    left:  {mass: mpart}
    right: {mass: mpart}
  links:
    - {mass: mc, inertia: mc*Ln^2/12}
  tool: {inertia: It}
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

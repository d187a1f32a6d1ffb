# Planar five-bar (RRRRR, the paper's running example, Fig. 3).
# Two legs of two bars each meet at the end-effector E; the base revolutes
# at P1 and P2 are actuated. All joint axes are +z, the motion lies in the
# xy plane and gravity acts along -y.
robot: five_bar
description: planar 2-dof five-bar, the paper's running example
gravity: [0, -g0, 0]
plane: [0, 0, 1]
parameters: {g0: 9.81, lp: 0.15, la: 0.20, mp: 0.30, ma: 0.20, mE: 0.05,
             Irot: 1.0e-4, fv: 0.01, fc: 0.02, fp: 0.001}
platform: {kind: point, mass: mE, joint: {viscous: fp}}
home: {p: [0, 0.25, 0], branches: [1, -1]}  # elbows out, like the oracle
legs:
  - name: leg1
    base: [-0.10, 0, 0]
    elements:
      - name: p1
        type: bar
        length: lp
        joint: {kind: revolute, axis: [0, 0, 1]}
        actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc}
        parts: [{at: input, mass: mp, com: lp/2, inertia: {perp: mp*lp^2/12, axial: 0}}]
      - name: a1
        type: bar
        length: la
        joint: {kind: revolute, axis: [0, 0, 1], viscous: fp}
        parts: [{at: input, mass: ma, com: la/2, inertia: {perp: ma*la^2/12, axial: 0}}]
  - name: leg2
    base: [0.10, 0, 0]
    elements:
      - name: p2
        type: bar
        length: lp
        joint: {kind: revolute, axis: [0, 0, 1]}
        actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc}
        parts: [{at: input, mass: mp, com: lp/2, inertia: {perp: mp*lp^2/12, axial: 0}}]
      - name: a2
        type: bar
        length: la
        joint: {kind: revolute, axis: [0, 0, 1], viscous: fp}
        parts: [{at: input, mass: ma, com: la/2, inertia: {perp: ma*la^2/12, axial: 0}}]

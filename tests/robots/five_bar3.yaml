# A test robot (not bundled): robots/five_bar.yaml with a third RR leg from
# (0, 0.45, 0) to E, its base revolute actuated too: 3 actuators for 2 dof,
# so from_joints takes Gauss-Newton steps (tests/test_from_joints_twin.cpp).
robot: five_bar3
description: planar 2-dof five-bar with a third actuated leg (redundant actuation)
gravity: [0, -g0, 0]
plane: [0, 0, 1]
parameters: {g0: 9.81, lp: 0.15, la: 0.20, mp: 0.30, ma: 0.20, mE: 0.05,
             Irot: 1.0e-4, fv: 0.01, fc: 0.02, fp: 0.001}
platform: {kind: point, mass: mE, joint: {viscous: fp}}
home: {p: [0, 0.25, 0], branches: [1, -1, 1]}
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
  - name: leg3
    base: [0, 0.45, 0]
    elements:
      - name: p3
        type: bar
        length: lp
        joint: {kind: revolute, axis: [0, 0, 1]}
        actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc}
        parts: [{at: input, mass: mp, com: lp/2, inertia: {perp: mp*lp^2/12, axial: 0}}]
      - name: a3
        type: bar
        length: la
        joint: {kind: revolute, axis: [0, 0, 1], viscous: fp}
        parts: [{at: input, mass: ma, com: la/2, inertia: {perp: ma*la^2/12, axial: 0}}]

# Gough-Stewart platform (6-UPS): six actuated struts, universal joints at
# the base, spherical joints at the platform. Each strut has two bodies, a
# cylinder fixed to its base end and a rod fixed to its platform end, so its
# centre of mass and inertia move with the length d. The platform is a full
# rigid body with a non-diagonal inertia tensor (about its centre of mass, in
# the platform frame). Base radius 0.5 m, platform radius 0.3 m.
robot: gough_stewart
description: Gough-Stewart 6-UPS platform with two-body struts and a spatial platform
gravity: [0, 0, -g0]
parameters: {g0: 9.81, mcyl: 1.6, ccyl: 0.20, Icyl: 0.025, mrod: 0.9, crod: 0.22, Irod: 0.015,
             mP: 12.0, Ixx: 0.45, Iyy: 0.52, Izz: 0.80, Ixy: 0.02, Ixz: -0.015, Iyz: 0.01,
             mrot: 0.3, fv: 15.0, fc: 4.0, fu: 0.01, ft: 0.01}
platform: {kind: spatial, mass: mP, inertia: [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]}
home: {p: [0, 0, 0.7], R: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
legs:
  - name: leg1
    base: [0.489073800367, -0.103955845409, 0]
    attach: [0.200739181908, -0.222943447643, 0]
    tip: {kind: spherical, viscous: ft}
    elements:
      - {name: s1, type: telescopic, joint: {kind: universal, viscous: fu},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: input, mass: mcyl, com: ccyl, inertia: {perp: Icyl}},
                 {at: output, mass: mrod, com: crod, inertia: {perp: Irod}}]}
  - name: leg2
    base: [0.489073800367, 0.103955845409, 0]
    attach: [0.200739181908, 0.222943447643, 0]
    tip: {kind: spherical, viscous: ft}
    elements:
      - {name: s2, type: telescopic, joint: {kind: universal, viscous: fu},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: input, mass: mcyl, com: ccyl, inertia: {perp: Icyl}},
                 {at: output, mass: mrod, com: crod, inertia: {perp: Irod}}]}
  - name: leg3
    base: [-0.154508497187, 0.475528258148, 0]
    attach: [0.0927050983125, 0.285316954889, 0]
    tip: {kind: spherical, viscous: ft}
    elements:
      - {name: s3, type: telescopic, joint: {kind: universal, viscous: fu},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: input, mass: mcyl, com: ccyl, inertia: {perp: Icyl}},
                 {at: output, mass: mrod, com: crod, inertia: {perp: Irod}}]}
  - name: leg4
    base: [-0.334565303179, 0.371572412739, 0]
    attach: [-0.29344428022, 0.0623735072453, 0]
    tip: {kind: spherical, viscous: ft}
    elements:
      - {name: s4, type: telescopic, joint: {kind: universal, viscous: fu},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: input, mass: mcyl, com: ccyl, inertia: {perp: Icyl}},
                 {at: output, mass: mrod, com: crod, inertia: {perp: Irod}}]}
  - name: leg5
    base: [-0.334565303179, -0.371572412739, 0]
    attach: [-0.29344428022, -0.0623735072453, 0]
    tip: {kind: spherical, viscous: ft}
    elements:
      - {name: s5, type: telescopic, joint: {kind: universal, viscous: fu},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: input, mass: mcyl, com: ccyl, inertia: {perp: Icyl}},
                 {at: output, mass: mrod, com: crod, inertia: {perp: Irod}}]}
  - name: leg6
    base: [-0.154508497187, -0.475528258148, 0]
    attach: [0.0927050983125, -0.285316954889, 0]
    tip: {kind: spherical, viscous: ft}
    elements:
      - {name: s6, type: telescopic, joint: {kind: universal, viscous: fu},
         actuator: {mobility: d, rotor_inertia: mrot, viscous: fv, coulomb: fc},
         parts: [{at: input, mass: mcyl, com: ccyl, inertia: {perp: Icyl}},
                 {at: output, mass: mrod, com: crod, inertia: {perp: Irod}}]}

robot: r
plane: [0, 0, 1]
gravity: [0, -1e308, 1e-320]
parameters: {l: 1.7976931348623157e308, m: 4.9e-324, s: 0.5, h: 123456789012345678901234567890}
platform: {kind: point, mass: m*1e300*1e300}
home: {p: [1e300, 1e300, 0]}
legs:
  - name: leg1
    base: [-99999999999999999999999999999999999999, 0, 0]
    elements:
      - {name: p1, type: bar, length: l*10, joint: {kind: revolute, axis: [0, 0, 1e300]}, actuator: {mobility: joint, rotor_inertia: 2^1000, viscous: 10^-400}, parts: [{mass: 1e-290/1e10, com: s/2}]}
      - {name: a1, type: bar, length: s^64, joint: {kind: revolute, axis: [0, 0, 1]}}
  - name: leg2
    base: [1e15, 0, 0]
    elements:
      - {name: p2, type: bar, length: 2^-1074, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: 1e16+1-1e16, joint: {kind: revolute, axis: [0, 0, 1]}}

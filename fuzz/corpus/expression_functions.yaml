robot: r
plane: [0, 0, 1]
parameters: {l: 0.5, m: 0.1, g0: 9.81}
gravity: [0, -sqrt(g0^2), 0*sin(l)]
platform: {kind: point, mass: sqrt(m)*sqrt(m)}
legs:
  - name: leg1
    base: [-cos(Pi/3)/5, 0, 0]
    elements:
      - {name: p1, type: bar, length: sqrt(l^2 + (l/2)^2), joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint, rotor_inertia: exp(-10)}, parts: [{mass: m, com: l/2, inertia: {perp: m*l^2/12, axial: 0}}]}
      - {name: a1, type: bar, length: l*(1+1/3), joint: {kind: revolute, axis: [0, 0, 1]}, parts: [{mass: m, com: sin(l)}]}
  - name: leg2
    base: [atan2(1, 1)/Pi*0.4, 0, 0]
    elements:
      - {name: p2, type: bar, length: pow(l, 2)*4, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: 1/(l-l+2), joint: {kind: revolute, axis: [0, 0, 1]}}

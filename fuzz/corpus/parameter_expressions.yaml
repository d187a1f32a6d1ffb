robot: pexpr
plane: [0, 0, 1]
gravity: [0, -g0, 0]
parameters: {g0: 9.81, l: 0.5, m: 0.1, k: 2, c: 0.1}
platform: {kind: point, mass: m/(k - 1), joint: {viscous: c^2/(l + 1)}}
home: {p: [sqrt(l - 0.25)/5, 2*l*sqrt(k/2) - 0.4, 0]}
legs:
  - name: leg1
    base: [-c, 0, 0]
    elements:
      - {name: p1, type: bar, length: sqrt(l^2 - c^2), joint: {kind: revolute, axis: [0, 0, 1]},
         actuator: {mobility: joint, rotor_inertia: m*c^2/2, viscous: 1/(100*k), coulomb: sqrt(c)/10},
         parts: [{mass: m*(1 + c), com: sqrt(l^2 - c^2)/2, inertia: {perp: m*l^2/12, axial: m*c^2/(2*k)}}]}
      - {name: a1, type: bar, length: l/(k - 1), joint: {kind: revolute, axis: [0, 0, 1], viscous: c/k},
         parts: [{mass: m/k, com: [l/2, c/10, 0]}]}
  - name: leg2
    base: [c, 0, 0]
    elements:
      - {name: p2, type: bar, length: sqrt(l^2 - c^2), joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: l/(k - 1), joint: {kind: revolute, axis: [0, 0, 1]}}

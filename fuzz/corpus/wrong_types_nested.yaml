robot: r
plane: [0, 0, 1]
parameters: {l: "0.5", m: yes, k: 0x10, n: .inf}
platform: {kind: [point], mass: {m: 1}}
legs:
  - name: 12
    base: {x: 0}
    elements:
      - {name: p1, type: bar, length: [l], joint: revolute, actuator: joint, parts: {mass: 1}}
      - name: a1
        type: 7
        length: ~
        joint: {kind: revolute, axis: [0, 0, 1]}
        parts: [{mass: [1], com: {c: 1}, inertia: 5}]

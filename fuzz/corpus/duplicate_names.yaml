robot: r
robot: s
plane: [0, 0, 1]
parameters: {l: 0.5, l: 0.6}
platform: {kind: point}
legs:
  - name: leg1
    base: [0, 0, 0]
    elements:
      - {name: p1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: p1, type: bar, length: l, joint: {kind: revolute, kind: universal}}
  - name: leg1
    base: [0.2, 0, 0]
    elements:
      - {name: p2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}

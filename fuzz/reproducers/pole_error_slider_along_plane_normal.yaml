robot: r
plane: [0, 0, 1]
platform: {kind: point}
legs:
  - name: leg1
    base: [0, 0, 0]
    elements:
      - {name: s1, type: telescopic, joint: {kind: fixed, direction: [0, 0, 1]}, actuator: {mobility: d}}
      - {name: a1, type: bar, length: 1, joint: {kind: revolute}}
  - name: leg2
    base: [1, 0, 0]
    elements:
      - {name: p2, type: bar, length: 1, joint: {kind: revolute}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: 1, joint: {kind: revolute}}

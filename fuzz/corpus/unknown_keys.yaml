robot: r
plane: [0, 0, 1]
parameters: {l: 0.5}
platfrom: {kind: point}
platform: {kind: point, mas: 1}
legs:
  - name: leg1
    bases: [0, 0, 0]
    elements:
      - {name: p1, type: bar, lenght: l, joint: {kind: revolute, axes: [0, 0, 1]}, actuator: {mobilty: joint}}

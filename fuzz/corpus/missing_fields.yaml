description: no robot, no platform kind, elements without joint
plane: [0, 0, 1]
platform: {mass: 1}
legs:
  - base: [0, 0, 0]
    elements:
      - {name: p1, length: 1, actuator: {}}
      - {name: a1, type: bar, joint: {}}
      - {name: t1, type: telescopic, joint: {kind: fixed}, parts: [{com: 1}, {mass: 1}]}
  - name: leg2

robot: [r]
description: {a: b}
plane: zero
parameters: [l, 0.5]
platform: point
legs: {name: leg1}
home: 3

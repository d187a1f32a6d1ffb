robot: r
parameters: {m: 0.1}
platform: {kind: point, mass: sqrt(m - 1)}

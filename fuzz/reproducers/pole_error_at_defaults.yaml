robot: r
parameters: {m: 0.1}
platform: {kind: point, mass: 1/(m - 0.1)}

robot: r
parameters: {m: 0.5}
platform: {kind: point, mass: m^1000000000}

robot: r
platform: {kind: point, mass: 9^(9^9)}

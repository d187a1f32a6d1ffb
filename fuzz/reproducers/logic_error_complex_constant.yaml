robot: r
platform: {kind: point, mass: log(-1)}

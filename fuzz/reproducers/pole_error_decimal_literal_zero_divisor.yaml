robot: r
gravity: [1/0.0, 0, 0]

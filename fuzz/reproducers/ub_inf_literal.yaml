robot: r
gravity: [1e999, 0, 0]

robot: r
parameters: {l: 0.5, m: 0.1
platform: {kind: point}
legs:
	- name: leg1
    base: [0, 0, 0
  elements: "unterminated

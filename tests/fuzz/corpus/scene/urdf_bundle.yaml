robots:
  - name: a
    urdf: ../tests/data/two_link.urdf
    space: R2
    start: [0, 0]
    goal: [1, 0]
bundles:
  - name: b
    levels:
      - [{robot: a, geometry: {links: 1}, space: R1}]

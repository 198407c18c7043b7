# A KUKA iiwa from ../shared (test input only): 7-dof fixed-base chain.
name: KUKA iiwa (shared)
workspace: {min: [-2, -2, -0.5], max: [2, 2, 2.5]}
robots:
  - name: iiwa
    urdf: ../../../shared/robots/kuka_iiwa/model.urdf
    space: R7
    start: [0, 0.5, 0, -1.0, 0, 0.5, 0]
    goal: [1.0, 0.5, 0, -1.0, 0, 0.5, 0]
bundles:
  - name: first-three
    levels:
      - [{robot: iiwa, geometry: {links: 3}, space: R3}]

# Drone crossing manipulators (paper Sec. 4 "Drone Crossing Manipulators",
# Fig. 11 / Fig. 6f), 20 dof: two fixed-base 7-dof arms (assets/robots/arm7,
# KUKA-iiwa-like; R7 each) stand side by side 0.7 m apart and reach forward
# across each other; they must swap which arm is on top (arm1 above at the
# start, below at the goal). A quadrotor (assets/robots/quadrotor, SE3) flies
# from behind the arms (-x) to the front (+x), through the space between and
# around them.
# Minima: bundle 'arms-first' plans the arms alone first (R7 x R7, 14 dof):
# one arm passes the other in front or behind (forward/backward motions, as in
# the two-arm demonstration), plus variants with extra joint rotations. Then
# the drone as its inscribed sphere in R3 (17 dof): above or below the arms or
# around their sides. Last the full problem (20 dof), where minima differ in
# how the drone turns while it passes.
name: Drone crossing manipulators
workspace: {min: [-1.0, -1.0, 0.15], max: [1.4, 1.0, 1.6]}
robots:
  - name: arm1
    urdf: ../assets/robots/arm7.urdf
    color: [0.95, 0.55, 0.1]
    space: R7
    base: {xyz: [0.0, -0.35, 0.0]}
    start: [0.66, 0.5, 0, 0.8, 0, 0, 0]
    goal: [0.66, 0.9, 0, 0.9, 0, 0, 0]
  - name: arm2
    urdf: ../assets/robots/arm7.urdf
    color: [0.2, 0.5, 0.95]
    space: R7
    base: {xyz: [0.0, 0.35, 0.0]}
    start: [-0.66, 0.9, 0, 0.9, 0, 0, 0]
    goal: [-0.66, 0.5, 0, 0.8, 0, 0, 0]
  - name: drone
    urdf: ../assets/robots/quadrotor.urdf
    color: [0.3, 0.8, 0.4]
    space: SE3
    start: [-0.7, 0.0, 0.65, 0, 0, 0]
    goal: [1.1, 0.0, 0.65, 0, 0, 0]
obstacles:
  - name: floor
    shape: {type: box, size: [2.6, 2.2, 0.1]}
    pose: {xyz: [0.2, 0.0, -0.051]}
    color: [0.6, 0.6, 0.62]
bundles:
  - name: arms-first
    levels:
      - [arm1, arm2]
      - [arm1, arm2, {robot: drone, geometry: sphere, space: R3}]
    expected: [5, 2, 4]   # paper: 5 arm minima, drone above/below, 4 rotations
# Level 1 samples 14 joint values uniformly: with the paper's visibility radius
# (0.15 of the extent) its sparse roadmap stays disconnected for thousands of
# samples, so this scene widens it to 0.25. No sample budget: the stopping
# rule ends every expansion.
explorer:
  minima: 5
  seed: 1
  visibility: 0.25
  resolution: 0.01

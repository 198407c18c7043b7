# Drones on a tree (paper Sec. 4 "Drones on a Tree", Fig. 7 / Fig. 6b), 12 dof:
# two quadrotors (assets/robots/quadrotor.urdf, span 0.46 m) in SE3 start on
# one side of a tree (-x, at heights 0.45 and 0.9) and must reach the same
# heights on the other side (+x). The tree: a trunk 1.7 m high, four branches
# leaving it above 1 m and a crown of five spheres; the trunk blocks the
# straight paths.
# Minima: bundle 'spheres' first plans drone 1 as its inscribed sphere
# (radius 0.065) in R3: left or right around the trunk, and longer ones over
# or through the crown (the paper found five). Then drone 2's sphere is added
# (R3 x R3, both left, one each side, ...) below the chosen minimum, and last
# the full SE3 x SE3 problem: the paper found one there. Minima in which a
# drone flips a full turn about itself are hidden as cycling
# (minima/Cycling.h; seeds 1-3 list the one unturned way).
# Lifting the small spheres to the full drones needs more clearance than the
# optimized sphere paths keep; the visibility radius is widened from the
# paper's 0.15 to 0.25 of the extent so that the full level connects with
# 1000 samples per expansion.
name: Drones on a tree
workspace: {min: [-1.5, -1.5, 0.15], max: [1.5, 1.5, 2.6]}
robots:
  - name: drone1
    urdf: ../assets/robots/quadrotor.urdf
    color: [0.95, 0.55, 0.1]
    space: SE3
    start: [-1.2, 0.0, 0.45, 0, 0, 0]
    goal: [1.2, 0.0, 0.45, 0, 0, 0]
  - name: drone2
    urdf: ../assets/robots/quadrotor.urdf
    color: [0.2, 0.5, 0.95]
    space: SE3
    start: [-1.2, 0.0, 0.9, 0, 0, 0]
    goal: [1.2, 0.0, 0.9, 0, 0, 0]
obstacles:
  - name: ground
    shape: {type: box, size: [3.4, 3.4, 0.1]}
    pose: {xyz: [0.0, 0.0, -0.05]}
    color: [0.45, 0.6, 0.35]
  - name: trunk
    shape: {type: cylinder, radius: 0.12, length: 1.7}
    pose: {xyz: [0.0, 0.0, 0.85]}
    color: [0.45, 0.3, 0.15]
  # Branches: cylinders leaving the trunk above 1 m, tilted up by 0.9 rad.
  - name: branch_left
    shape: {type: cylinder, radius: 0.04, length: 0.7}
    pose: {xyz: [0.0, 0.3, 1.25], rpy: [-0.9, 0.0, 0.0]}
    color: [0.45, 0.3, 0.15]
  - name: branch_right
    shape: {type: cylinder, radius: 0.04, length: 0.7}
    pose: {xyz: [0.0, -0.3, 1.3], rpy: [0.9, 0.0, 0.0]}
    color: [0.45, 0.3, 0.15]
  - name: branch_front
    shape: {type: cylinder, radius: 0.035, length: 0.6}
    pose: {xyz: [0.25, 0.0, 1.4], rpy: [0.0, 0.9, 0.0]}
    color: [0.45, 0.3, 0.15]
  - name: branch_back
    shape: {type: cylinder, radius: 0.035, length: 0.6}
    pose: {xyz: [-0.25, 0.0, 1.35], rpy: [0.0, -0.9, 0.0]}
    color: [0.45, 0.3, 0.15]
  # Crown: spheres around the top of the trunk.
  - name: crown_top
    shape: {type: sphere, radius: 0.35}
    pose: {xyz: [0.0, 0.0, 1.9]}
    color: [0.2, 0.55, 0.2]
  - name: crown_left
    shape: {type: sphere, radius: 0.25}
    pose: {xyz: [0.0, 0.5, 1.7]}
    color: [0.25, 0.6, 0.2]
  - name: crown_right
    shape: {type: sphere, radius: 0.25}
    pose: {xyz: [0.0, -0.5, 1.75]}
    color: [0.25, 0.6, 0.2]
  - name: crown_front
    shape: {type: sphere, radius: 0.22}
    pose: {xyz: [0.45, 0.05, 1.8]}
    color: [0.2, 0.6, 0.25]
  - name: crown_back
    shape: {type: sphere, radius: 0.22}
    pose: {xyz: [-0.45, -0.05, 1.75]}
    color: [0.2, 0.6, 0.25]
bundles:
  - name: spheres
    levels:
      - [{robot: drone1, geometry: sphere, space: R3}]
      - [{robot: drone1, geometry: sphere, space: R3}, {robot: drone2, geometry: sphere, space: R3}]
    expected: [5, 3, 1]   # paper: 5 around the tree, 3 for drone 2, 1 full
# A sample budget overrides the stopping rule. Under the rule the full
# level lists more minima that pass the tree alike and turn the drones alike
# (seeds 1-10 at 85edd9b: 31 minima, 10 such repeats, most of them a drone
# turning out and back, runs of 8 to 63 s; with 1000 samples: 15 minima,
# 1 repeat, 1.6 to 6.5 s; README, Demonstrations).
explorer:
  minima: 5
  samples: 1000
  seed: 1
  visibility: 0.25
  resolution: 0.01

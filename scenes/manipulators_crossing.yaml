# Manipulators crossing (paper Sec. 4 "Manipulators Crossing", Fig. 10 /
# Fig. 6e), 18 dof: two mobile manipulators (assets/robots/mobile_manipulator:
# a cylinder base of radius 0.3 with a 6-dof arm, SE2xR6 = 9 dof each) at a
# crossing of two corridors 1.0 wide (too narrow for the bases to pass side by
# side). m1 drives west -> east, m2 south -> north; both carry their arm
# reaching forward over the base, and turn it to the side at the goal. The
# walls are 0.15 high, below the arms (shoulders at 0.42), so they confine only
# the bases; the arms can still hit each other, the bases and the floor.
# Minima: bundle 'bases' first reduces each robot to its base disk in R2
# (equivalent to two disks crossing): two minima, m1 through the crossing first
# or m2 first. On the full problem each lifts to minima that differ in how the
# arms turn (the paper found three for one base minimum).
name: Manipulators crossing
workspace: {min: [-1.4, -1.4, 0.0], max: [1.4, 1.4, 2.0]}
robots:
  - name: m1
    urdf: ../assets/robots/mobile_manipulator.urdf
    color: [0.95, 0.55, 0.1]
    space: SE2xR6
    base: {xyz: [0, 0, 0.15]}
    #      x     y    yaw  j1     j2   j3   j4   j5 j6
    start: [-1.05, 0.0, 0.0, 0.0, 0.4, 1.2, 0.8, 0, 0]
    goal: [1.05, 0.0, 0.0, 1.5708, 0.4, 1.2, 0.8, 0, 0]
  - name: m2
    urdf: ../assets/robots/mobile_manipulator.urdf
    color: [0.2, 0.5, 0.95]
    space: SE2xR6
    base: {xyz: [0, 0, 0.15]}
    start: [0.0, -1.05, 1.5708, 0.0, 0.4, 1.2, 0.8, 0, 0]
    goal: [0.0, 1.05, 1.5708, -1.5708, 0.4, 1.2, 0.8, 0, 0]
obstacles:
  # Four corner blocks leave corridors |y| < 0.5 (east-west) and |x| < 0.5.
  - name: block_ne
    shape: {type: box, size: [1.2, 1.2, 0.15]}
    pose: {xyz: [1.1, 1.1, 0.075]}
  - name: block_nw
    shape: {type: box, size: [1.2, 1.2, 0.15]}
    pose: {xyz: [-1.1, 1.1, 0.075]}
  - name: block_se
    shape: {type: box, size: [1.2, 1.2, 0.15]}
    pose: {xyz: [1.1, -1.1, 0.075]}
  - name: block_sw
    shape: {type: box, size: [1.2, 1.2, 0.15]}
    pose: {xyz: [-1.1, -1.1, 0.075]}
  # Corridor ends.
  - name: end_west
    shape: {type: box, size: [0.1, 1, 0.15]}
    pose: {xyz: [-1.75, 0, 0.075]}
  - name: end_east
    shape: {type: box, size: [0.1, 1, 0.15]}
    pose: {xyz: [1.75, 0, 0.075]}
  - name: end_south
    shape: {type: box, size: [1, 0.1, 0.15]}
    pose: {xyz: [0, -1.75, 0.075]}
  - name: end_north
    shape: {type: box, size: [1, 0.1, 0.15]}
    pose: {xyz: [0, 1.75, 0.075]}
  - name: floor
    shape: {type: box, size: [3.6, 3.6, 0.1]}
    pose: {xyz: [0.0, 0.0, -0.051]}
    color: [0.6, 0.6, 0.62]
bundles:
  - name: bases
    levels:
      - [{robot: m1, geometry: {links: 0}, space: R2}, {robot: m2, geometry: {links: 0}, space: R2}]
    expected: [2, 3]   # paper: who goes first; 3 arm rotations
# The full level samples the arms uniformly in a 14-dimensional fiber; the
# paper's visibility radius (0.15 of the extent) leaves the sparse roadmap
# disconnected there, so this scene widens it to 0.25. A sample budget
# overrides the stopping rule here. Under the rule the 18-dof full level
# ends by itself since minima that meet after they are listed are taken
# out (it ran into the 60 s cap before), but with nothing to judge its
# minima by off the plane it is no better: seeds 1-6 at 85edd9b list 4, 4,
# 4, 3, 1, 2 full-level minima in 6 to 15 s a run, and with 1500 samples
# 4, 2, 2, 3, 3, 5 in 3 to 9 s.
explorer:
  minima: 5
  samples: 1500
  seed: 1
  visibility: 0.25
  resolution: 0.01

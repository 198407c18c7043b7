# Two-arm manipulator (paper Sec. 4 "Two-Arm Manipulator Baxter", Fig. 8),
# 14 dof: our Baxter-like torso_two_arms robot (assets/robots), each arm a
# 7-dof fixed-base chain; the joint vector is left_j1..left_j7, right_j1..
# right_j7. Start: both forearms crossed horizontally in front of the torso,
# the left arm on top; goal: the mirror pose with the right arm on top.
# Minima: the arms must swap heights without passing through each other; the
# paper found two: the left arm moves backward and down (behind the right
# forearm), or forward and down (in front of it). Bundle 'full' plans the
# whole 14-dof problem in one level (as in the paper); bundle 'left-first'
# first plans the left arm alone (R7, the right arm removed), then both.
name: Two-arm torso
workspace: {min: [-1.0, -1.2, 0.0], max: [1.4, 1.2, 2.0]}
robots:
  - name: torso
    urdf: ../assets/robots/torso_two_arms.urdf
    space: R14
    base: {xyz: [0, 0, 0]}
    #       left: j1   j2    j3      j4   j5 j6 j7   right: j1  j2   j3     j4   j5 j6 j7
    start: [0.2, -0.2, -1.5708, 1.4, 0, 0, 0, -0.2, 0.3, 1.5708, 1.4, 0, 0, 0]
    goal: [0.2, 0.3, -1.5708, 1.4, 0, 0, 0, -0.2, -0.2, 1.5708, 1.4, 0, 0, 0]
obstacles:
  - name: floor
    shape: {type: box, size: [2.4, 2.4, 0.1]}
    pose: {xyz: [0.2, 0.0, -0.06]}
    color: [0.6, 0.6, 0.62]
bundles:
  - name: full
    levels:
      - [torso]
    expected: [2]   # paper: left arm backward-down / forward-down
  - name: left-first
    levels:
      - [{robot: torso, geometry: {links: 7}, space: R7}]
# Uniform samples in R14 are rarely within the paper's visibility radius (0.15
# of the extent) of each other; 0.25 lets a few thousand connect start and goal.
explorer:
  minima: 5
  seed: 1
  visibility: 0.25
  resolution: 0.01

# Crossing disks (paper Fig. 4): two disks on orthogonal segments through a
# common point. Two local minima: disk 1 passes first, or disk 2 does.
name: Crossing disks (default scene)
workspace: {min: [-1, -1, -0.2], max: [1, 1, 0.2]}
robots:
  - name: disk1
    shape: {type: disk, radius: 0.2, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R1-line
    start: [-0.8, 0.0]
    goal: [0.8, 0.0]
  - name: disk2
    shape: {type: disk, radius: 0.2, height: 0.1}
    color: [0.2, 0.5, 0.95]
    space: R1-line
    start: [0.0, -0.8]
    goal: [0.0, 0.8]
bundles:
  - name: full
    levels: []
    expected: [2]       # the paper's count: disk 1 first, disk 2 first
explorer:
  minima: 5
  seed: 1
  resolution: 0.01

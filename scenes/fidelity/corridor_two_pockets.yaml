# Fidelity case: two disks swap places in a corridor one disk wide (0.26 for
# disks of diameter 0.2) with a side pocket on either wall, facing each
# other. One disk waits in a pocket while the other passes. Ground truth: two
# classes, disk 1 passes north or south of disk 2 (the winding of their
# relative vector is +pi or -pi): which disk steps aside, into which pocket,
# deforms into the same two. A narrow passage, twice over.
name: Two disks swapping in a corridor with two pockets
workspace: {min: [-1, -0.5, -0.1], max: [1, 0.5, 0.1]}
robots:
  - name: disk1
    shape: {type: disk, radius: 0.1, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R2
    start: [-0.7, 0.0]
    goal: [0.7, 0.0]
  - name: disk2
    shape: {type: disk, radius: 0.1, height: 0.1}
    color: [0.2, 0.5, 0.95]
    space: R2
    start: [0.7, 0.0]
    goal: [-0.7, 0.0]
obstacles:
  - name: south wall west
    shape: {type: box, size: [0.86, 0.37, 0.2]}
    pose: {xyz: [-0.57, -0.315, 0.0]}
  - name: south wall east
    shape: {type: box, size: [0.86, 0.37, 0.2]}
    pose: {xyz: [0.57, -0.315, 0.0]}
  - name: south pocket end
    shape: {type: box, size: [0.28, 0.1, 0.2]}
    pose: {xyz: [0.0, -0.45, 0.0]}
  - name: north wall west
    shape: {type: box, size: [0.86, 0.37, 0.2]}
    pose: {xyz: [-0.57, 0.315, 0.0]}
  - name: north wall east
    shape: {type: box, size: [0.86, 0.37, 0.2]}
    pose: {xyz: [0.57, 0.315, 0.0]}
  - name: north pocket end
    shape: {type: box, size: [0.28, 0.1, 0.2]}
    pose: {xyz: [0.0, 0.45, 0.0]}

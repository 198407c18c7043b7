# Fidelity case: two disks swap places in a corridor one disk wide (0.26 for
# disks of diameter 0.2) with one side pocket halfway. One disk waits in the
# pocket while the other passes. Ground truth: two classes, disk 1 or disk 2
# takes the pocket (the winding of their relative vector is +pi or -pi). A
# narrow passage: uniform samples rarely fall inside the corridor.
name: Two disks swapping in a corridor with a pocket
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
  - name: south wall
    shape: {type: box, size: [2.0, 0.37, 0.2]}
    pose: {xyz: [0.0, -0.315, 0.0]}
  - name: north wall west
    shape: {type: box, size: [0.86, 0.37, 0.2]}
    pose: {xyz: [-0.57, 0.315, 0.0]}
  - name: north wall east
    shape: {type: box, size: [0.86, 0.37, 0.2]}
    pose: {xyz: [0.57, 0.315, 0.0]}
  - name: pocket end
    shape: {type: box, size: [0.28, 0.1, 0.2]}
    pose: {xyz: [0.0, 0.45, 0.0]}

# Fidelity case: two disks swap places in an open square. Ground truth: two
# classes, disk 2 passes disk 1 on its left or on its right (the winding of
# their relative vector is +pi or -pi); windings of 3 pi and more cycle.
name: Two disks swapping in the open
workspace: {min: [-1, -1, -0.1], max: [1, 1, 0.1]}
robots:
  - name: disk1
    shape: {type: disk, radius: 0.2, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R2
    start: [-0.6, 0.0]
    goal: [0.6, 0.0]
  - name: disk2
    shape: {type: disk, radius: 0.2, height: 0.1}
    color: [0.2, 0.5, 0.95]
    space: R2
    start: [0.6, 0.0]
    goal: [-0.6, 0.0]

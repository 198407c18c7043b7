# Fidelity case: four disks on four segments through one point, 45 degrees
# apart (k = 4). As for three disks, every pair's relative vector turns by
# +pi or -pi, and all 2^6 = 64 sign combinations are reachable: the 4! = 24
# passing orders, and 40 in which one disk backs up through the crossing once
# (counted by enumerating crossing events; none needs more than one step
# back). Ground truth: all 64. A stress case for recall and the candidate
# cap: minima is raised so that the cap is not what limits recall.
name: Four crossing disks
workspace: {min: [-1, -1, -0.2], max: [1, 1, 0.2]}
robots:
  - name: disk1
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R1-line
    start: [-0.8, 0.0]
    goal: [0.8, 0.0]
  - name: disk2
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.2, 0.5, 0.95]
    space: R1-line
    start: [-0.565685, -0.565685]
    goal: [0.565685, 0.565685]
  - name: disk3
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.3, 0.8, 0.4]
    space: R1-line
    start: [0.0, -0.8]
    goal: [0.0, 0.8]
  - name: disk4
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.8, 0.3, 0.7]
    space: R1-line
    start: [0.565685, -0.565685]
    goal: [-0.565685, 0.565685]
explorer:
  minima: 70        # room for the 64 classes; no sample budget (the stopping rule)
  budget: 45        # seconds, a cap below bench --fidelity's 60 s watchdog
  resolution: 0.01

# Fidelity case: four disks on four segments through one point, 45 degrees
# apart (k = 4). As for three disks, a class is a reduced walk on the edges
# of the 4-cube (the passing word). Ground truth: the 4! = 24 passing orders,
# the 24 cheapest classes; the 96 walks with one back-up and the longer ones
# are real classes past the truth ("beyond truth" in bench --fidelity). A
# stress case for recall: minima leaves room past the 24, so that the cap is
# not what limits it.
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
  minima: 70        # room past the 24 orders; no sample budget (the stopping rule)
  budget: 45        # seconds, a cap below bench --fidelity's 60 s watchdog
  resolution: 0.01

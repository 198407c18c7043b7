# Fidelity case: three disks on three segments through one point, 60 degrees
# apart (k = 3 of the paper's crossing disks). Each pair of disks can meet
# only at the crossing, so each pair's relative vector turns by +pi or -pi:
# which of the two passes first. Ground truth: all 2^3 = 8 sign combinations.
# Six are the 3! passing orders. The other two are cyclic (1 before 2, 2
# before 3, 3 before 1): one disk passes the crossing, backs up through it to
# let the next one by, and passes again. No pair winds more than pi, so they
# are not cycling by the explorer's rule (a loop is 2 pi): they are real
# ways to solve the problem, one robot stepping back, and they count.
name: Three crossing disks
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
    start: [-0.4, -0.69282]
    goal: [0.4, 0.69282]
  - name: disk3
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.3, 0.8, 0.4]
    space: R1-line
    start: [0.4, -0.69282]
    goal: [-0.4, 0.69282]
explorer:
  minima: 10        # room for the 8 classes; no sample budget (the stopping rule)
  resolution: 0.01

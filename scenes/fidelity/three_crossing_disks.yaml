# Fidelity case: three disks on three segments through one point, 60 degrees
# apart (k = 3 of the paper's crossing disks). The disks can meet only at the
# crossing, so the free space deforms onto the edges of a cube (each disk
# before or past the point, at most one at it), and a class is a reduced
# walk on that cube: the passing word ("disk1+ disk2+ disk1- disk3+ disk1+").
# Ground truth: the 12 words with at most one back-up, the 12 cheapest
# classes. Six are the 3! passing orders. In the other six one disk passes,
# backs up through the crossing to let the next one by, and passes again;
# which disk backs up tells them apart (their windings cannot: they give
# only 2 sign combinations). No pair winds more than pi, so none cycles by
# the explorer's rule. Longer words (two back-ups, costlier) are real
# classes too and are listed past the truth ("beyond truth" in the table):
# minima leaves room for them (at most 18 listed over seeds 1-20), so that a
# costlier class found early cannot take a truth class's place. With 12, a
# cap that fills, full recall came in 11 of 20 runs.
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
  minima: 20        # room past the 12; no sample budget (the stopping rule)
  resolution: 0.01

# Fidelity case: one disk passes two round pillars that stand above and below
# its straight start-goal line, the straight line free through the gap.
# Ground truth: three classes — through the gap, over both, under both (the
# winding of the disk about each pillar's centre tells them apart).
name: Disk between two pillars
workspace: {min: [-1, -1, -0.1], max: [1, 1, 0.1]}
robots:
  - name: disk
    shape: {type: disk, radius: 0.1, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R2
    start: [-0.8, 0.0]
    goal: [0.8, 0.0]
obstacles:
  - name: north
    shape: {type: cylinder, radius: 0.2, length: 0.2}
    pose: {xyz: [0.0, 0.35, 0.0]}
  - name: south
    shape: {type: cylinder, radius: 0.2, length: 0.2}
    pose: {xyz: [0.0, -0.35, 0.0]}

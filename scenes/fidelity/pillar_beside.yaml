# Fidelity case: one disk passes one round pillar that stands just beside its
# free straight start-goal line. Ground truth: two classes, below the pillar
# (the straight line) and above it.
name: Disk beside a pillar
workspace: {min: [-1, -1, -0.1], max: [1, 1, 0.1]}
robots:
  - name: disk
    shape: {type: disk, radius: 0.1, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R2
    start: [-0.8, 0.0]
    goal: [0.8, 0.0]
obstacles:
  - name: pillar
    shape: {type: cylinder, radius: 0.15, length: 0.2}
    pose: {xyz: [0.0, 0.3, 0.0]}

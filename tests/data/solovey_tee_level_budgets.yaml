# Test input: the Solovey tee (scenes/solovey_tee.yaml) as it shipped until
# 24 Dec 2026, with sample budgets per level and per expansion. The tests of
# per-level budgets (the panel's switch, the bundle editor's and the scene
# file edit's handling of 'samples' lists) read this file; the bundle editor
# and file-edit tests replay a user's report made on exactly this text.
name: Solovey tee
workspace: {min: [-0.8, -0.18, -0.1], max: [0.8, 0.93, 0.1]}
robots:
  - name: disk1
    shape: {type: disk, radius: 0.1, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R2
    start: [-0.55, 0.0]
    goal: [0.55, 0.0]
  - name: disk2
    shape: {type: disk, radius: 0.1, height: 0.1}
    color: [0.2, 0.5, 0.95]
    space: R2
    start: [0, 0.0]
    goal: [0, 0.0]
  - name: disk3
    shape: {type: disk, radius: 0.1, height: 0.1}
    color: [0.3, 0.8, 0.4]
    space: R2
    start: [0.55, 0.0]
    goal: [-0.55, 0.0]
obstacles:
  # Corridor: inner region x in [-0.8, 0.8], y in [-0.18, 0.18].
  - name: wall_bottom
    shape: {type: box, size: [1.8, 0.1, 0.2]}
    pose: {xyz: [0, -0.23, 0.0]}
  - name: wall_top_left
    shape: {type: box, size: [0.72, 0.1, 0.2]}
    pose: {xyz: [-0.54, 0.23, 0.0]}
  - name: wall_top_right
    shape: {type: box, size: [0.72, 0.1, 0.2]}
    pose: {xyz: [0.54, 0.23, 0.0]}
  - name: wall_left
    shape: {type: box, size: [0.1, 0.56, 0.2]}
    pose: {xyz: [-0.85, 0, 0.0]}
  - name: wall_right
    shape: {type: box, size: [0.1, 0.56, 0.2]}
    pose: {xyz: [0.85, 0, 0.0]}
  # Stem: inner region x in [-0.18, 0.18], y in [0.18, 0.93].
  - name: stem_left
    shape: {type: box, size: [0.1, 0.85, 0.2]}
    pose: {xyz: [-0.23, 0.605, 0.0]}
  - name: stem_right
    shape: {type: box, size: [0.1, 0.85, 0.2]}
    pose: {xyz: [0.23, 0.605, 0.0]}
  - name: stem_cap
    shape: {type: box, size: [0.56, 0.1, 0.2]}
    pose: {xyz: [0, 0.98, 0.0]}
bundles:
  - name: '123'
    levels:
      - [disk3]
      - [disk2, disk3]
    expected: [1, 1, 1]   # paper: one minimum per level
    samples: [5000, 20000, 40000]
  - name: '321'
    levels:
      - [disk1]
      - [disk1, disk2]
    expected: [1, 1, 2]   # paper: two on the full problem
    samples: [5000, 20000, 40000]
explorer:
  minima: 5
  budget: 0.2
  samples: 20000
  seed: 1
  resolution: 0.01

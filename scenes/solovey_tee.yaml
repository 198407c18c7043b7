# Solovey tee (paper Sec. 4 "Solovey Tee", Fig. 5 / Fig. 6d; Solovey et al.
# 2016), 6 dof: three disks (radius 0.1) in R2. A corridor along x, 0.36 wide
# (one disk fits, two side by side do not), and a stem of the same width going
# up (+y) from the middle, 0.75 deep: room for two disks in single file. The
# disks start in the corridor in order 1, 2, 3 from left to right and must end
# reversed (3, 2, 1); disk 2 starts and ends under the stem. Some disks have to
# wait in the stem while the others pass.
# Minima: bundle '123' (remove disk 1, then disk 2: base = disk 3 alone, then
# disks 2 + 3, then all) has one minimum class per level: disk 3 goes straight
# to the left while disks 2 and then 1 step into the stem and come out behind
# it. Bundle '321' (base = disk 1, then disks 1 + 2, then all): disk 2 waits in
# the stem for disk 1, then disk 3 waits in the stem while 1 and 2 pass; the
# paper reports two similar minima on the full problem.
# No sample budget: the stopping rule ends every expansion. Measured with
# it (`bench scenes/solovey_tee.yaml --bundle B --seeds 10`, 24 Dec 2026):
# the full level saturates after a median 146000 (321) and 129000 (123)
# samples, 2.5 to 5.4 s a run, and lists 3 to 5 minima of as many classes
# (core/bench/TeeClasses.h); '321' reaches the paper's two with every seed.
# It shipped with per-level budgets until then (5000, 20000, 40000
# samples, chosen on seed 1; about 1.2 s a run); `samples` in a bundle still
# sets such budgets, as an override of the rule.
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
  - name: '321'
    levels:
      - [disk1]
      - [disk1, disk2]
    expected: [1, 1, 2]   # paper: two on the full problem
explorer:
  minima: 5
  seed: 1
  resolution: 0.01

# Bhattacharya square (paper Sec. 4 "Bhattacharya Square", Fig. 9 / Fig. 6c;
# Bhattacharya et al. 2018), 6 dof: three labelled disks (radius 0.15) in a
# unit square [0, 1] x [0, 1] closed by walls. Disks 1 and 2 exchange their
# corners on the main diagonal; disk 3 crosses on the other diagonal, so every
# pair has to pass each other near the centre.
# Minima: bundle 'disks12' removes disk 3. Its base (disks 1 + 2, 4 dof) has
# two minima: disk 1 passes disk 2 on one side or the other (equivalently:
# disk 1 or disk 2 goes through the centre first). On the full problem each
# has up to four children: disk 3 goes before or after disk 1 and before or
# after disk 2 (the paper found only two of the four: narrow passages).
# No sample budget: under the stopping rule with N = 5 the bundle level
# lists the four, each once, with every one of seeds 1-20 (explore --auto
# --bundle disks12; 8 to 16 s a run, the first bundle minimum a median 5.6 s
# in). Its sampling saturates (28000-109000 samples) since useful cycles no
# longer hold the rule open, and minima that differ by the braid relation
# merge (minima/Pulling.h).
name: Bhattacharya square
workspace: {min: [0.0, 0.0, -0.1], max: [1.0, 1.0, 0.1]}
robots:
  - name: disk1
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.95, 0.55, 0.1]
    space: R2
    start: [0.2, 0.2]
    goal: [0.8, 0.8]
  - name: disk2
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.2, 0.5, 0.95]
    space: R2
    start: [0.8, 0.8]
    goal: [0.2, 0.2]
  - name: disk3
    shape: {type: disk, radius: 0.15, height: 0.1}
    color: [0.3, 0.8, 0.4]
    space: R2
    start: [0.2, 0.8]
    goal: [0.8, 0.2]
obstacles:
  - name: wall_south
    shape: {type: box, size: [1.2, 0.1, 0.2]}
    pose: {xyz: [0.5, -0.05, 0.0]}
  - name: wall_north
    shape: {type: box, size: [1.2, 0.1, 0.2]}
    pose: {xyz: [0.5, 1.05, 0.0]}
  - name: wall_west
    shape: {type: box, size: [0.1, 1.2, 0.2]}
    pose: {xyz: [-0.05, 0.5, 0.0]}
  - name: wall_east
    shape: {type: box, size: [0.1, 1.2, 0.2]}
    pose: {xyz: [1.05, 0.5, 0.0]}
bundles:
  - name: disks12
    levels:
      - [disk1, disk2]
    expected: [2, 4]   # paper: 1 first / 2 first; disk 3 before/after 1 and 2
explorer:
  seed: 1
  resolution: 0.01

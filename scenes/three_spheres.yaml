# Three spheres on line segments (paper Fig. 3). Spheres 1 and 2 cross at the
# origin, sphere 3 crosses sphere 1's segment further along. Removing sphere 3
# gives the bundle R^3 -> R^2: the base has two minima (1 or 2 first) and each
# has two children on the full problem (3 before or after 1).
name: Three spheres on segments
workspace: {min: [-1.2, -1.2, -0.5], max: [1.2, 1.2, 0.5]}
robots:
  - name: sphere1
    shape: {type: sphere, radius: 0.15}
    color: [0.95, 0.55, 0.1]
    space: R1-line
    start: [-1.0, 0.0, 0.0]
    goal: [1.0, 0.0, 0.0]
  - name: sphere2
    shape: {type: sphere, radius: 0.15}
    color: [0.2, 0.5, 0.95]
    space: R1-line
    start: [0.0, -1.0, 0.0]
    goal: [0.0, 1.0, 0.0]
  - name: sphere3
    shape: {type: sphere, radius: 0.15}
    color: [0.3, 0.8, 0.4]
    space: R1-line
    start: [0.5, -1.0, 0.0]
    goal: [0.5, 1.0, 0.0]
bundles:
  - name: remove-sphere3
    levels:
      - [sphere1, sphere2]
    expected: [2, 2]   # Fig. 3: p2, p3 project onto one base minimum
# No sample budget: the stopping rule ends every expansion. The full level
# then lists a median 4 minima (2 to 4 over seeds 1-10, 0.5 to 2.9 s a run),
# each its own class by core/bench/SegmentClasses.h: the figure's two and
# costlier classes in which sphere 1 waits or backs up between the crossings.
explorer:
  minima: 5
  seed: 1
  resolution: 0.005

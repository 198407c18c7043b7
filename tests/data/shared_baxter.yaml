# Baxter from ../shared (test input only): two 7-dof arms, 14 dof.
name: Baxter (shared)
workspace: {min: [-2, -2, -1], max: [2, 2, 2]}
robots:
  - name: baxter
    urdf: ../../../shared/robots/baxter_description/baxter_14dof.urdf
    space: R14
    start: [0, -0.5, 0, 1.0, 0, 0.5, 0, 0, -0.5, 0, 1.0, 0, 0.5, 0]
    goal: [0.4, -0.5, 0, 1.0, 0, 0.5, 0, -0.4, -0.5, 0, 1.0, 0, 0.5, 0]
explorer: {minima: 2, samples: 200, seed: 1, resolution: 0.01}

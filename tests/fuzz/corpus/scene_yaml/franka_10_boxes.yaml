# Ten boxes around the Franka Panda (robot base frame, metres): a table top, two pillars, shelves and clutter.
# Used by bench_collision (about 30% of uniformly random configurations collide with this scene or themselves).
obstacles:
  - {type: box, size: [1.2, 1.2, 0.04], position: [0.45, 0.0, -0.1]}        # table top, clear of the base
  - {type: box, size: [0.08, 0.08, 0.9], position: [0.55, 0.45, 0.45]}      # pillar
  - {type: box, size: [0.08, 0.08, 0.9], position: [0.55, -0.45, 0.45]}     # pillar
  - {type: box, size: [0.4, 0.25, 0.02], position: [0.6, 0.3, 0.55]}        # shelf
  - {type: box, size: [0.4, 0.25, 0.02], position: [0.6, -0.3, 0.35]}       # shelf
  - {type: box, size: [0.1, 0.1, 0.1], position: [0.5, 0.0, 0.05]}          # clutter on the table
  - {type: box, size: [0.15, 0.1, 0.2], position: [0.35, 0.35, 0.1]}
  - {type: box, size: [0.1, 0.2, 0.15], position: [0.35, -0.3, 0.075], rpy: [0, 0, 0.5]}
  - {type: box, size: [0.02, 1.0, 0.8], position: [-0.5, 0.0, 0.4]}         # wall behind the robot
  - {type: box, size: [0.2, 0.2, 0.2], position: [0.0, 0.6, 0.9]}           # box overhead, to the left

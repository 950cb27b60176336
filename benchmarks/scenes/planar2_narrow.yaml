# Suite planar2_narrow: a wall across planar2's joint space at q1 in [0.8, 1.2] with one narrow gap,
# q2 in (1.0, 1.15) (0.15 rad), that the query (-0.5, -0.8) -> (2.5, 2.0) must pass.
cspace_obstacles:
  - {type: box, lower: [0.8, -3.2], upper: [1.2, 1.0]}
  - {type: box, lower: [0.8, 1.15], upper: [1.2, 3.2]}

# Suite planar2_obstacles: workspace obstacles in the plane of the KEF paper's 2-link arm (metres), beyond the
# first link's reach (2 m) where the free minimal-energy motion from (-0.5, -0.8) to (2.5, 2.0) swings its
# second link; start and goal are collision-free. The geodesic grows from 12.8805 to 13.1196 (fast marching,
# 401^2, this mask).
obstacles:
  - {type: sphere, radius: 0.5, position: [3.0, -1.4, 0]}
  - {type: box, size: [0.4, 0.4, 1.0], position: [2.6, 0.6, 0], rpy: [0, 0, 0.3]}
  - {type: cylinder, radius: 0.3, length: 1.0, position: [-0.6, 2.7, 0]}

obstacles:
  - {type: box, size: [0.2, 0.3, 0.4], position: [1, 0, 0], rpy: [0, 0.1, 0.2]}
  - {type: sphere, radius: 0.3, position: [0, 1.5, 0]}
  - {type: cylinder, radius: 0.1, length: 0.5, position: [-1, 0, 0]}
  - {type: mesh, file: part.stl, scale: [1, 1, 1]}
cspace_obstacles:
  - {type: ball, center: [0.5, -0.5], radius: 0.2}
  - {type: box, lower: [1, 1], upper: [1.5, 1.2]}

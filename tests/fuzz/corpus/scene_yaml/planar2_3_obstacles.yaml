# Three workspace obstacles in the plane of the KEF paper's 2-link arm (metres), like the paper's Fig. 2.
obstacles:
  - {type: sphere, radius: 0.5, position: [2.2, 2.2, 0]}
  - {type: box, size: [0.6, 0.6, 1.0], position: [-2.5, 1.5, 0], rpy: [0, 0, 0.4]}
  - {type: cylinder, radius: 0.35, length: 1.0, position: [1.0, -2.8, 0]}

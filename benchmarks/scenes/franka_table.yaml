# Suite franka_table: a table in front of the Franka Panda (robot base frame, metres; top surface 1 cm below the
# base, clear of it) and a box on it to reach over.
obstacles:
  - {type: box, size: [0.8, 1.4, 0.04], position: [0.62, 0.0, -0.03]}   # table top
  - {type: box, size: [0.2, 0.4, 0.3], position: [0.55, 0.0, 0.14]}     # box on the table

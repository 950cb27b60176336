# Suite franka_tabletop: the Franka Panda standing on a table (table top at z = 0 under its base, as a Panda is
# mounted), a shelf on the table in front of it (open towards the robot, compartments z 0.31-0.67 and above) and a
# box to its right (robot base frame, metres). No allowed contact is needed: the collision geometry is the
# published meshes, and link0 ends at z = 0.
obstacles:
  - {name: table, type: box, size: [1.4, 1.6, 0.04], position: [0.35, 0.0, -0.02]}
  - {name: shelf_back, type: box, size: [0.02, 0.62, 0.70], position: [0.93, 0.0, 0.35]}
  - {name: shelf_left, type: box, size: [0.32, 0.02, 0.70], position: [0.77, 0.31, 0.35]}
  - {name: shelf_right, type: box, size: [0.32, 0.02, 0.70], position: [0.77, -0.31, 0.35]}
  - {name: shelf_board, type: box, size: [0.32, 0.62, 0.02], position: [0.77, 0.0, 0.30]}
  - {name: shelf_top, type: box, size: [0.32, 0.62, 0.02], position: [0.77, 0.0, 0.68]}
  - {name: box, type: box, size: [0.16, 0.16, 0.16], position: [0.40, -0.45, 0.08]}

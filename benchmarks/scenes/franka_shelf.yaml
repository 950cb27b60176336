# Suite franka_shelf: a shelf with two levels in front of the Franka Panda (robot base frame, metres): back and
# side panels and three boards, leaving two compartments (z 0.11-0.44 and 0.46-0.79).
obstacles:
  - {type: box, size: [0.02, 0.8, 1.0], position: [0.86, 0.0, 0.5]}     # back panel
  - {type: box, size: [0.35, 0.02, 1.0], position: [0.675, 0.4, 0.5]}   # side panel, left
  - {type: box, size: [0.35, 0.02, 1.0], position: [0.675, -0.4, 0.5]}  # side panel, right
  - {type: box, size: [0.35, 0.8, 0.02], position: [0.675, 0.0, 0.1]}   # bottom board
  - {type: box, size: [0.35, 0.8, 0.02], position: [0.675, 0.0, 0.45]}  # middle board
  - {type: box, size: [0.35, 0.8, 0.02], position: [0.675, 0.0, 0.8]}   # top board

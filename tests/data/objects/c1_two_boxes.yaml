# Two of C1's four boxes at their demonstrated poses.
objects:
  - {type: box_purple, id: "1", position: [3.00, 3.00, 0.75], yaw: -90}
  - {type: box_big_red, id: "1", position: [3.70, 2.95, 0.75], yaw: -60}

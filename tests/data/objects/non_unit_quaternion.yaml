objects:
  - {type: box_purple, id: "1", position: [3.00, 3.00, 0.75], orientation: [1, 1, 0, 0]}

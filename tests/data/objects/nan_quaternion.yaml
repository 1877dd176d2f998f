objects:
  - {type: box_purple, id: "1", position: [3.00, 3.00, 0.75], orientation: [.nan, 0, 0, 1]}

# Shelf board heights outside (0, height], and levels on a table.
world:
  room: {size: [8, 6, 2.6]}
  furniture:
    - {name: shelf, kind: shelf, position: [1, 1], size: [1, 0.4, 1.8],
       levels: [0, 0.8, 2.0]}  # expect: world.furniture[0].levels[0] | (0, 1.8]
# expect line 6: world.furniture[0].levels[2] | (0, 1.8]
    - {name: table, kind: table, position: [3, 1], size: [1, 1, 0.7],
       levels: [0.4]}  # expect: world.furniture[1].levels | shelf
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

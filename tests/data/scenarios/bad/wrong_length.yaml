# Lists of the wrong length.
world:
  room: {size: [8, 6]}  # expect: world.room.size | 3 numbers
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8, 1]}  # expect: constellations[0].objects[0].position | 4 items

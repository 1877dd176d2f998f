# Two constellations with the same number.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - {number: 3, robot_start: {x: 1, y: 1}, objects: []}
  - {number: 3, robot_start: {x: 1, y: 1}, objects: []}  # expect: constellations[1].number | duplicate

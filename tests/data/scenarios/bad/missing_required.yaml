# Required keys missing, reported at their mapping.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup}  # expect: object_types[0].size | missing
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1}  # expect: constellations[0].robot_start.y | missing
    objects: []

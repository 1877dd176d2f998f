# A quaternion with a NaN component.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8], orientation: [.nan, 0, 0, 1]}  # expect: constellations[0].objects[0].orientation[0] | finite

# NaN and infinity are not numbers here.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot:
  radius: .nan  # expect: robot.radius | finite
  max_linear_speed: .inf  # expect: robot.max_linear_speed | finite
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

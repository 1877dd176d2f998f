# A key given twice in one mapping.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot:
  radius: 0.3
  wheel_base: 0.5
  radius: 0.4  # expect: robot.radius | duplicate
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

# A string for a number, a scalar for a list, a list for a mapping, a quoted number.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: 0.1}  # expect: object_types[0].size | list
robot:
  radius: wide  # expect: robot.radius | number
  wheel_base: "0.5"  # expect: robot.wheel_base | string
  ptu: [1, 2]  # expect: robot.ptu | mapping
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

# Lines of sight that are not unit or zero.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - name: cup
    size: [0.08, 0.08, 0.1]
    lines_of_sight:
      - [0, 0, 2]  # expect: object_types[0].lines_of_sight[0] | unit
      - [0, 0, 0]  # expect: object_types[0].lines_of_sight[1] | zero
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

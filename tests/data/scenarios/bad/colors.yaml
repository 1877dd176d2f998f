# Colour components outside [0, 1] and a colour of the wrong length.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1], color: [1.5, 0, 0]}  # expect: object_types[0].color[0] | [0, 1]
  - {name: mug, size: [0.08, 0.08, 0.1], color: [1, 0]}  # expect: object_types[1].color | 3 or 4
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

# Cut short inside a flow sequence.
# expect line 12: constellations[0].objects[0] | cut short
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2
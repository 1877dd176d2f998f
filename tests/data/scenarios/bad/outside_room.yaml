# An object and the robot start outside the room, a start pan beyond the PTU.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 9, y: 1,  # expect: constellations[0].robot_start.x | outside the room
                  pan: 30}  # expect: constellations[0].robot_start.pan | PTU
    objects:
      - {type: cup, position: [2, 2, 3.0]}  # expect: constellations[0].objects[0].position | outside the room

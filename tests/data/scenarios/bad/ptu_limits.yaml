# PTU limits with min > max.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot:
  ptu: {pan: [20, -20],  # expect: robot.ptu.pan | min
        tilt: [25, -45]}  # expect: robot.ptu.tilt | min
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

# Sizes, radii, speeds and runtimes that must be positive.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, -0.08, 0.1],  # expect: object_types[0].size[1] | > 0
     detection_runtime: 0}  # expect: object_types[0].detection_runtime | > 0
robot:
  radius: 0  # expect: robot.radius | > 0
  ptu: {pan_speed: -5}  # expect: robot.ptu.pan_speed | > 0
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

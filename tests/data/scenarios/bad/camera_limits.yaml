# ncp >= fcp and a field of view outside (0, 180).
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot:
  camera:
    fovx: 180  # expect: robot.camera.fovx | (0, 180)
    fovy: 0  # expect: robot.camera.fovy | (0, 180)
    ncp: 1.5
    fcp: 0.4  # expect: robot.camera.fcp | ncp
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

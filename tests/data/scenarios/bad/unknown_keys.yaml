# Unknown keys at several levels, each with a did-you-mean.
world:
  room: {size: [8, 6, 2.6]}
  boundary_wall: false  # expect: world.boundary_wall | 'boundary_walls'
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot:
  camera: {fovxx: 30}  # expect: robot.camera.fovxx | 'fovx'
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}
parameter: {seed: 1}  # expect: parameter | 'parameters'

# The object type's mesh file exists but is not a mesh: `asr validate` must reject it.
world:
  room: {size: [4.0, 4.0, 2.5]}
object_types:
  - {name: thing, mesh: corrupt.obj, size: [0.1, 0.1, 0.1]}
robot: {radius: 0.3}
constellations:
  - number: 1
    robot_start: {x: 1.0, y: 1.0, heading: 0}
    objects:
      - {type: thing, position: [2.0, 2.0, 0.0]}

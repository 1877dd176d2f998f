# The box stands 5 cm deep inside the table top: `asr validate` must reject it.
world:
  room: {size: [4.0, 4.0, 2.5]}
  furniture:
    - {name: table, kind: table, position: [2.0, 2.0], size: [1.0, 0.6, 0.75]}
object_types:
  - {name: box, size: [0.1, 0.1, 0.2]}
robot: {radius: 0.3}
constellations:
  - number: 1
    robot_start: {x: 2.0, y: 0.8, heading: 90}
    objects:
      - {type: box, position: [2.0, 2.0, 0.70]}

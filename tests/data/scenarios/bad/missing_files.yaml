# A mesh and a recording that do not exist; the message shows the resolved path.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, mesh: ../meshes/no_such_cup.obj}  # expect: object_types[0].mesh | tests/data/scenarios/meshes/no_such_cup.obj
robot: {}
scenes:
  - name: s
    recording: {file: no_such.sqlite, pattern: p}  # expect: scenes[0].recording.file | not found
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

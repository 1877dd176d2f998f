# Duplicate furniture, object type and scene names.
world:
  room: {size: [8, 6, 2.6]}
  furniture:
    - {name: table, position: [1, 1], size: [1, 1, 0.7]}
    - {name: table, position: [3, 1], size: [1, 1, 0.7]}  # expect: world.furniture[1].name | line 5
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
  - {name: cup, size: [0.08, 0.08, 0.1]}  # expect: object_types[1].name | duplicate
robot: {}
scenes:
  - {name: s, objects: [{type: cup, trajectory: [{position: [2, 2, 0.8]}]}]}
  - {name: s, objects: [{type: cup, trajectory: [{position: [2, 2, 0.8]}]}]}  # expect: scenes[1].name | duplicate
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

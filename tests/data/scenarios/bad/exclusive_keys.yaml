# objects and recording in one scene; trajectory and slide_square in one object.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
scenes:
  - name: a
    objects:
      - {type: cup, trajectory: [{position: [2, 2, 0.8]}],
         slide_square: {position: [2, 2, 0.8], side: 0.1, samples: 4}}  # expect: scenes[0].objects[0].slide_square | not both
  - name: b
    objects: []
    recording: {file: ../recordings/placeholder.sqlite, pattern: p}  # expect: scenes[1].recording | not both
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

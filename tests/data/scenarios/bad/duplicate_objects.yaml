# The same (type, id) twice in a scene and in a constellation.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
scenes:
  - name: s
    objects:
      - {type: cup, id: 1, trajectory: [{position: [2, 2, 0.8]}]}
      - {type: cup, id: "1", trajectory: [{position: [2, 2, 0.8]}]}  # expect: scenes[0].objects[1] | duplicate
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}
      - {type: cup, id: "0", position: [2, 2, 0.9]}  # expect: constellations[0].objects[1] | duplicate

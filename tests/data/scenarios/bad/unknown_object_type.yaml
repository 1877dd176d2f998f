# Scenes and constellations referring to undeclared object types.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
scenes:
  - name: s
    objects:
      - {type: cpu, trajectory: [{position: [2, 2, 0.8]}]}  # expect: scenes[0].objects[0].type | 'cup'
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cupp, position: [2, 2, 0.8]}  # expect: constellations[0].objects[0].type | 'cup'

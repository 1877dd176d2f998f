# Trajectories of unequal length in one scene.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
scenes:
  - name: s
    objects:
      - {type: cup, id: 1, trajectory: [{position: [2, 2, 0.8]}, {position: [2, 2, 0.9]}]}
      - {type: cup, id: 2, slide_square: {position: [2, 2, 0.8], side: 0.1, samples: 3}}  # expect: scenes[0].objects[1].slide_square | equal length
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

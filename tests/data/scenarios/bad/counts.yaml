# Counts that must be positive integers.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
scenes:
  - name: s
    objects:
      - {type: cup, slide_square: {position: [2, 2, 0.8], side: 0.1, samples: 0}}  # expect: scenes[0].objects[0].slide_square.samples | positive
  - name: t
    objects:
      - {type: cup, slide_square: {position: [2, 2, 0.8], side: 0.1, samples: 4, phase: 4}}  # expect: scenes[1].objects[0].slide_square.phase | [0, samples)
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}
parameters:
  nbv: {sphere_samples: 0, max_iterations: 2.5}  # expect: parameters.nbv.sphere_samples | positive
# expect line 20: parameters.nbv.max_iterations | integer
  state_machine: {max_views: -1}  # expect: parameters.state_machine.max_views | positive

# Probabilities and ratios outside [0, 1].
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}
parameters:
  state_machine:
    too_many_deactivated_ratio: 1.2  # expect: parameters.state_machine.too_many_deactivated_ratio | [0, 1]
    required_scene_confidence: -0.1  # expect: parameters.state_machine.required_scene_confidence | [0, 1]

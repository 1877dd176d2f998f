# The state machine's settings of the search past the paper (docs/asr-loop.md, "A search that
# does not give up"): each bad value is reported at its key.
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
    prediction_orientation_error: -5  # expect: parameters.state_machine.prediction_orientation_error | in [0, 90]
    widening_steps: -1  # expect: parameters.state_machine.widening_steps | >= 0
    place_on_support: maybe  # expect: parameters.state_machine.place_on_support | true or false
    support_distance: -0.3  # expect: parameters.state_machine.support_distance | >= 0
    direct_search: 1  # expect: parameters.state_machine.direct_search | true or false
    direct_search_radius: 0  # expect: parameters.state_machine.direct_search_radius | > 0
    occlusion_by_found_objects: sometimes  # expect: parameters.state_machine.occlusion_by_found_objects | true or false

# The settings that make the paper's loop (docs/asr-loop.md, "The paper's loop"): each bad value
# is reported at its key.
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
  nbv:
    box_rule: quartered  # expect: parameters.nbv.box_rule | unknown box rule
    box_radii: 0  # expect: parameters.nbv.box_radii | > 0
  state_machine:
    nbv_retries: -1  # expect: parameters.state_machine.nbv_retries | >= 0
    seen_test: corners  # expect: parameters.state_machine.seen_test | unknown seen test
    update_fallback: nowhere  # expect: parameters.state_machine.update_fallback | unknown update fallback

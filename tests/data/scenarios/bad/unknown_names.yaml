# Unknown furniture kind, rater, overview framing and instance selection, with did-you-mean.
world:
  room: {size: [8, 6, 2.6]}
  furniture:
    - {name: t, kind: tabel, position: [1, 1], size: [1, 1, 0.7]}  # expect: world.furniture[0].kind | 'table'
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}
parameters:
  recognition: {rater: simpel}  # expect: parameters.recognition.rater | 'simple'
  render: {overview_framing: stpe}  # expect: parameters.render.overview_framing | 'step'
  state_machine: {instance_selection: greddy}  # expect: parameters.state_machine.instance_selection | 'greedy'

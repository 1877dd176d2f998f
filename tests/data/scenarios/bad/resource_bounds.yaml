# Values that would take more memory or time than a run can have (docs/scenario-format.md,
# "Resource bounds"): each is reported at its key, before anything is allocated.
world:
  room: {size: [70000, 50000, 2.6]}  # expect: world.room.size | floor map would have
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
    sphere_samples: 100000000  # expect: parameters.nbv.sphere_samples | <= 10000
    hex_radius: 0.000001  # expect: parameters.nbv.hex_radius | >= 0.01
    start_spacing: 0.005  # expect: parameters.nbv.start_spacing | >= 0.01
    min_spacing: 0.005  # no bound of its own: it only sets how many steps there may be
    max_iterations: 1000  # expect: parameters.nbv.max_iterations | <= 100
  state_machine:
    max_views: 1000000  # expect: parameters.state_machine.max_views | <= 1000
    time_limit: 1e9  # expect: parameters.state_machine.time_limit | <= 604800
    importance_resampled_size: 100000  # expect: parameters.state_machine.importance_resampled_size | <= 10000
    prediction_generation_factor: 1000  # expect: parameters.state_machine.prediction_generation_factor | <= 100
    widening_steps: 11  # expect: parameters.state_machine.widening_steps | <= 10
  render:
    width: 100000  # expect: parameters.render.width | <= 4096
    height: 5000  # expect: parameters.render.height | <= 4096
    camera_width: 8192  # expect: parameters.render.camera_width | <= 4096

# Impossible values in the simulation section: a zero time step, rates outside [0, 1],
# negative noise, an unknown detection profile and frustum mode, zero counts and an unknown key.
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
simulation:
  time_step: 0  # expect: simulation.time_step | (0, 1]
  navigation:
    grid_resolution: 0  # expect: simulation.navigation.grid_resolution | (0, 0.5]
    goal_tolerance: -0.1  # expect: simulation.navigation.goal_tolerance | > 0
    position_noise: -0.01  # expect: simulation.navigation.position_noise | >= 0
    max_planner_expansions: 0  # expect: simulation.navigation.max_planner_expansions | positive integer
  detection:
    profile: perfect  # expect: simulation.detection.profile | unknown detection profile 'perfect'
    frustum_mode: intersection  # expect: simulation.detection.frustum_mode | unknown frustum mode
    false_negative_rate: -0.2  # expect: simulation.detection.false_negative_rate | [0, 1]
    false_positive_rate: 1.5  # expect: simulation.detection.false_positive_rate | [0, 1]
    occlusion_points: 0  # expect: simulation.detection.occlusion_points | positive integer
    min_inside_fraction: 0  # expect: simulation.detection.min_inside_fraction | (0, 1]
    favourable_angle: 0  # expect: simulation.detection.favourable_angle | (0, 180]
  laser:
    beams: 0  # expect: simulation.laser.beams | positive integer
    rays: 10  # expect: simulation.laser.rays | unknown key

# NBV parameters that the estimator rejects: the loader runs the same NbvSettings::validate().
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
    omega_utility: 0  # expect: parameters.nbv.omega_utility | > 0
    normal_angle_threshold: 200  # expect: parameters.nbv.normal_angle_threshold | (0, 180]
    clearance: -0.1  # expect: parameters.nbv.clearance | >= 0

# Scenario C1 of the paper (Meissner et al. 2016, Sec. VII-A/B): scene S1, four boxes differently
# oriented on a table. ISMs pair big red with purple and small red with yellow; a third ISM
# relates the pairs (the tree is learnt from the demonstration below).
# Format: docs/scenario-format.md. Angles in degrees, lengths in metres, times in seconds.
name: C1

world:
  room: {size: [7.0, 5.0, 2.6]}
  boundary_walls: true
  wall_thickness: 0.1
  furniture:
    - name: table_1                       # the table of the demonstration (constellation 1)
      kind: table
      position: [3.0, 3.0]
      size: [2.0, 0.8, 0.75]
      color: [0.55, 0.38, 0.22]
    - name: table_2                       # the other table (constellation 2)
      kind: table
      position: [5.8, 1.6]
      yaw: -90
      size: [2.0, 0.8, 0.75]
      color: [0.45, 0.45, 0.5]
    - name: sideboard
      kind: mesh
      mesh: ../assets/furniture/sideboard.obj
      position: [0.9, 4.7]
      color: [0.75, 0.7, 0.6]
    - name: shelf
      kind: shelf
      position: [0.25, 1.2]
      size: [0.4, 1.0, 1.6]
      levels: [0.4, 0.8, 1.2]
      color: [0.6, 0.5, 0.4]

# Boxes face the robot with their +x side; they can be detected from a fan of directions around
# it (lines of sight, paper Sec. VI-B).
object_types:
  - name: box_big_red
    mesh: ../assets/objects/box_big_red.obj
    size: [0.20, 0.14, 0.10]
    color: [0.85, 0.1, 0.1]
    detection_runtime: 3.0
    lines_of_sight: &front_fan
      - [0.6963642, -0.6963642, 0.1736482]
      - [0.9098437, -0.3768696, 0.1736482]
      - [0.9848078, 0, 0.1736482]
      - [0.9098437, 0.3768696, 0.1736482]
      - [0.6963642, 0.6963642, 0.1736482]
      - [0.5416752, -0.5416752, 0.6427876]
      - [0.7077328, -0.2931525, 0.6427876]
      - [0.7660444, 0, 0.6427876]
      - [0.7077328, 0.2931525, 0.6427876]
      - [0.5416752, 0.5416752, 0.6427876]
  - name: box_purple
    mesh: ../assets/objects/box_purple.obj
    size: [0.16, 0.10, 0.12]
    color: [0.5, 0.15, 0.65]
    detection_runtime: 3.0
    lines_of_sight: *front_fan
  - name: box_small_red
    mesh: ../assets/objects/box_small_red.obj
    size: [0.10, 0.08, 0.06]
    color: [0.95, 0.3, 0.3]
    detection_runtime: 3.0
    lines_of_sight: *front_fan
  - name: box_yellow
    mesh: ../assets/objects/box_yellow.obj
    size: [0.12, 0.12, 0.08]
    color: [0.95, 0.85, 0.1]
    detection_runtime: 3.0
    lines_of_sight: *front_fan

# The MILD platform of the original system (docs/original-system.md, section 2).
robot:
  radius: 0.33
  wheel_base: 0.45
  max_linear_speed: 0.5
  max_angular_speed: 60
  max_linear_accel: 0.5
  max_angular_accel: 90
  ptu: {pan: [-20, 20], tilt: [-45, 25], pan_speed: 50, tilt_speed: 50}
  camera:
    ptu_position: [0.0, 0.0, 1.45]
    pivot_offset: [0.0, 0.0, 0.04]
    stereo_baseline: 0.153
    fovx: 30
    fovy: 20
    ncp: 0.4
    fcp: 1.5

# S1: every box slid by hand in a 10 cm square around its pose on table_1 (paper Sec. VII-A).
# Small red stands 16 cm from yellow (0.29 m before): the paper's first NBV holds this pair at
# once (Sec. VII-B), which its utility's 10 deg cone allows only below about 17 cm at 0.95 m
# depth. The two slide in step (same phase): at 16 cm an offset phase turns their relative
# direction enough for the tree builder to pair small red with purple instead (docs/asr-loop.md,
# "The scenarios").
# The phases (serpentine start steps) let the boxes move slightly out of step, so relative poses
# vary by up to about 5 cm over the demonstration (docs/asr-loop.md, "The scenarios").
scenes:
  - name: S1
    objects:
      - type: box_yellow
        id: "1"
        slide_square: {position: [2.25, 3.05, 0.75], yaw: -70, side: 0.10, samples: 25}
      - type: box_small_red
        id: "1"
        slide_square: {position: [2.40, 3.00, 0.75], yaw: -105, side: 0.10, samples: 25}
      - type: box_purple
        id: "1"
        slide_square: {position: [3.00, 3.00, 0.75], yaw: -90, side: 0.10, samples: 25}
      - type: box_big_red
        id: "1"
        slide_square: {position: [3.70, 2.95, 0.75], yaw: -60, side: 0.10, samples: 25, phase: 2}

constellations:
  - number: 1
    description: S1 as demonstrated on table_1; the robot stands in front of the purple box
    robot_start: {x: 3.0, y: 1.9, heading: 90, pan: 0, tilt: -30}
    objects:
      - {type: box_yellow, id: "1", position: [2.25, 3.05, 0.75], yaw: -70}
      - {type: box_small_red, id: "1", position: [2.40, 3.00, 0.75], yaw: -105}
      - {type: box_purple, id: "1", position: [3.00, 3.00, 0.75], yaw: -90}
      - {type: box_big_red, id: "1", position: [3.70, 2.95, 0.75], yaw: -60}
  - number: 2
    description: >-
      S1 moved to table_2 with the relative poses kept (constellation 1 turned by -90 deg about
      the table centre and carried from table_1 to table_2); the robot in front of the purple box
    robot_start: {x: 4.7, y: 1.6, heading: 0, pan: 0, tilt: -30}
    objects:
      - {type: box_yellow, id: "1", position: [5.85, 2.35, 0.75], yaw: -160}
      - {type: box_small_red, id: "1", position: [5.80, 2.20, 0.75], yaw: 165}
      - {type: box_purple, id: "1", position: [5.80, 1.60, 0.75], yaw: 180}
      - {type: box_big_red, id: "1", position: [5.75, 0.90, 0.75], yaw: -150}

# Sensitivity 0.5 m and 45 deg orientation deviation (paper footnote 7). The NBV and state-machine
# settings are the original system's (docs/original-system.md, NBV defaults and section 3).
parameters:
  seed: 1
  recognition: {sensitivity: 0.5, max_orientation_deviation: 45, rater: simple}
  render:
    width: 1280
    height: 720
    overview_eye: [3.5, -2.6, 6.2]
    overview_target: [3.5, 2.4, 0.3]
    overview_fovy: 50

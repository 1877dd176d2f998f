# Scenario C2 of the paper (Meissner et al. 2016, Sec. VII-A/C): scenes S2 and S3, searched at once.
#  - S2: two boxes on a table (paired by an ISM) related to a tea box on a shelf that was
#    demonstrated on two shelf levels.
#  - S3: three pairs of objects on distant tables (each pair an ISM, connected by two more ISMs);
#    the box pair is shared with S2.
# Format: docs/scenario-format.md. Angles in degrees, lengths in metres, times in seconds.
name: C2

world:
  room: {size: [10.0, 8.0, 2.6]}
  boundary_walls: true
  wall_thickness: 0.1
  furniture:
    - name: table_a                       # cup and plate
      kind: table
      position: [2.5, 1.8]
      size: [1.2, 0.8, 0.75]
      color: [0.55, 0.38, 0.22]
    - name: table_b                       # the two boxes shared by S2 and S3
      kind: table
      position: [7.5, 1.8]
      size: [1.2, 0.8, 0.75]
      color: [0.55, 0.38, 0.22]
    - name: table_c                       # salt and pepper
      kind: table
      position: [3.0, 6.4]
      size: [1.2, 0.8, 0.75]
      color: [0.55, 0.38, 0.22]
    - name: shelf                         # the tea box, opening towards -x
      kind: shelf
      position: [9.7, 4.5]
      yaw: 180
      size: [0.4, 1.0, 1.6]
      levels: [0.75, 1.25]
      color: [0.6, 0.5, 0.4]
    - name: sideboard
      kind: mesh
      mesh: ../assets/furniture/sideboard.obj
      position: [6.0, 7.6]
      color: [0.75, 0.7, 0.6]
    - name: chair_a
      kind: mesh
      mesh: ../assets/furniture/chair.obj
      position: [2.5, 2.55]
      yaw: -90
      color: [0.4, 0.3, 0.2]
  walls:
    - {from: [5.0, 8.0], to: [5.0, 5.5], thickness: 0.1, height: 2.6}

object_types:
  - name: cup
    mesh: ../assets/objects/cup.obj
    size: [0.10, 0.08, 0.10]
    color: [0.95, 0.85, 0.2]
    detection_runtime: 3.0
    lines_of_sight: &ring
      - [0.8660254, 0, 0.5]
      - [0.6123724, 0.6123724, 0.5]
      - [0, 0.8660254, 0.5]
      - [-0.6123724, 0.6123724, 0.5]
      - [-0.8660254, 0, 0.5]
      - [-0.6123724, -0.6123724, 0.5]
      - [0, -0.8660254, 0.5]
      - [0.6123724, -0.6123724, 0.5]
      - [0.5, 0, 0.8660254]
      - [0.3535534, 0.3535534, 0.8660254]
      - [0, 0.5, 0.8660254]
      - [-0.3535534, 0.3535534, 0.8660254]
      - [-0.5, 0, 0.8660254]
      - [-0.3535534, -0.3535534, 0.8660254]
      - [0, -0.5, 0.8660254]
      - [0.3535534, -0.3535534, 0.8660254]
  - name: plate
    mesh: ../assets/objects/plate.obj
    size: [0.24, 0.24, 0.02]
    color: [0.92, 0.92, 0.95]
    detection_runtime: 3.0
    lines_of_sight: *ring
  - name: cereal_box
    mesh: ../assets/objects/cereal_box.obj
    size: [0.19, 0.07, 0.28]
    color: [0.9, 0.45, 0.1]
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
  - name: milk_carton
    mesh: ../assets/objects/milk_carton.obj
    size: [0.07, 0.07, 0.20]
    color: [0.2, 0.45, 0.9]
    detection_runtime: 3.0
    lines_of_sight: *front_fan
  - name: tea_box
    mesh: ../assets/objects/tea_box.obj
    size: [0.16, 0.08, 0.07]
    color: [0.15, 0.6, 0.25]
    detection_runtime: 3.0
    lines_of_sight: *front_fan
  - name: salt_shaker
    mesh: ../assets/objects/salt_shaker.obj
    size: [0.05, 0.05, 0.09]
    color: [0.95, 0.95, 0.95]
    detection_runtime: 3.0
    lines_of_sight: *ring
  - name: pepper_mill
    mesh: ../assets/objects/pepper_mill.obj
    size: [0.05, 0.05, 0.16]
    color: [0.25, 0.2, 0.18]
    detection_runtime: 3.0
    lines_of_sight: *ring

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

# Objects slid by hand in 10 cm squares around their poses; the tea box on two shelf levels
# (paper Sec. VII-A, footnote 8). The phases (serpentine start steps) let paired objects move
# slightly out of step, so relative poses vary (docs/asr-loop.md, "The scenarios"). The pairs
# salt + pepper and cereal + milk stand about 16 cm apart (0.30 and 0.41 m before), so that one
# view can hold both, as the paper's Table III implies, and slide in step (same phase), so that
# the learnt trees stay the paper's (docs/asr-loop.md, "The scenarios").
scenes:
  - name: S2
    objects:
      - type: cereal_box
        id: "1"
        slide_square: {position: [7.30, 1.90, 0.75], yaw: -90, side: 0.10, samples: 32}
      - type: milk_carton
        id: "1"
        slide_square: {position: [7.45, 1.85, 0.75], yaw: -80, side: 0.10, samples: 32}
      - type: tea_box
        id: "1"
        slide_square: {position: [9.70, 4.50, 1.25], yaw: 180, side: 0.10, samples: 32,
                       heights: [0.75, 1.25], phase: 2}
  - name: S3
    objects:
      - type: cup
        id: "1"
        slide_square: {position: [2.35, 1.80, 0.75], yaw: -90, side: 0.10, samples: 25}
      - type: plate
        id: "1"
        slide_square: {position: [2.65, 1.85, 0.75], yaw: 0, side: 0.10, samples: 25, phase: 1}
      - type: cereal_box
        id: "1"
        slide_square: {position: [7.30, 1.90, 0.75], yaw: -90, side: 0.10, samples: 25}
      - type: milk_carton
        id: "1"
        slide_square: {position: [7.45, 1.85, 0.75], yaw: -80, side: 0.10, samples: 25}
      - type: salt_shaker
        id: "1"
        slide_square: {position: [2.85, 6.35, 0.75], yaw: 0, side: 0.10, samples: 25}
      - type: pepper_mill
        id: "1"
        slide_square: {position: [3.00, 6.40, 0.75], yaw: 0, side: 0.10, samples: 25}

constellations:
  - number: 3
    description: S2 and S3 as demonstrated; the robot stands in front of cup and plate
    robot_start: {x: 2.8, y: 0.75, heading: 105, pan: 0, tilt: -32}
    objects: &c2_demonstrated
      - {type: cup, id: "1", position: [2.35, 1.80, 0.75], yaw: -90}
      - {type: plate, id: "1", position: [2.65, 1.85, 0.75], yaw: 0}
      - {type: cereal_box, id: "1", position: [7.30, 1.90, 0.75], yaw: -90}
      - {type: milk_carton, id: "1", position: [7.45, 1.85, 0.75], yaw: -80}
      - {type: tea_box, id: "1", position: [9.70, 4.50, 1.25], yaw: 180}
      - {type: salt_shaker, id: "1", position: [2.85, 6.35, 0.75], yaw: 0}
      - {type: pepper_mill, id: "1", position: [3.00, 6.40, 0.75], yaw: 0}
  - number: 4
    description: >-
      constellation 3 with shifted objects (paper footnote 11): cup, plate, salt and pepper 30 cm
      towards -x (their relative poses kept), the tea box 30 cm along its shelf (+y); the boxes
      stay, so cup and plate see them 30 cm away from their trained poses
    robot_start: {x: 2.5, y: 0.75, heading: 105, pan: 0, tilt: -32}
    objects:
      - {type: cup, id: "1", position: [2.05, 1.80, 0.75], yaw: -90}
      - {type: plate, id: "1", position: [2.35, 1.85, 0.75], yaw: 0}
      - {type: cereal_box, id: "1", position: [7.30, 1.90, 0.75], yaw: -90}
      - {type: milk_carton, id: "1", position: [7.45, 1.85, 0.75], yaw: -80}
      - {type: tea_box, id: "1", position: [9.70, 4.80, 1.25], yaw: 180}
      - {type: salt_shaker, id: "1", position: [2.55, 6.35, 0.75], yaw: 0}
      - {type: pepper_mill, id: "1", position: [2.70, 6.40, 0.75], yaw: 0}
  - number: 5
    description: >-
      constellation 3 with the two boxes turned clockwise by 10 deg (paper footnote 12); the
      robot stands in front of them
    robot_start: {x: 6.9, y: 0.8, heading: 60, pan: 0, tilt: -26}
    objects:
      - {type: cup, id: "1", position: [2.35, 1.80, 0.75], yaw: -90}
      - {type: plate, id: "1", position: [2.65, 1.85, 0.75], yaw: 0}
      - {type: cereal_box, id: "1", position: [7.30, 1.90, 0.75], yaw: -100}
      - {type: milk_carton, id: "1", position: [7.45, 1.85, 0.75], yaw: -90}
      - {type: tea_box, id: "1", position: [9.70, 4.50, 1.25], yaw: 180}
      - {type: salt_shaker, id: "1", position: [2.85, 6.35, 0.75], yaw: 0}
      - {type: pepper_mill, id: "1", position: [3.00, 6.40, 0.75], yaw: 0}

# Sensitivity 1 m and 60 deg orientation deviation (paper footnote 7).
parameters:
  seed: 1
  recognition: {sensitivity: 1.0, max_orientation_deviation: 60, rater: simple}
  render:
    width: 1280
    height: 720
    # Left of the inner wall's plane (x = 5), so the overview shows the wall's side, not its edge.
    overview_eye: [4.2, -2.5, 8.5]
    overview_target: [5.0, 4.0, 0.5]
    overview_fovy: 60

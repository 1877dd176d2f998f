# Generated from a recording of the original ASR system by
#   asr scenario from-recording tests/data/asr-recordings/story_1/gedeck_rotated_normalized_marker_3_hillclimbing_optimized_mild.sqlite -o scenarios/story1-rotated-mild.yaml
# Do not edit: regenerate it. The world (tables, shelves, racks, room) is inferred from
# where the recorded objects stand; constellation k holds pattern k's objects at one
# recorded set (docs/recordings.md).
name: "story1-rotated-mild"
world:
  room: {size: [3.82, 3.55, 2.6]}
  boundary_walls: true
  wall_thickness: 0.1
  objects_may_overlap: true
  furniture:
    - {name: "table_1", kind: table, position: [1.910487, 1.777527, 0], yaw: 0, size: [0.804728, 0.543838, 0.698], color: [0.62, 0.47, 0.33]}
object_types:
  - name: "Cup"
    box: {min: [-0.0389, -0.0545, -0.0387], max: [0.0389, 0.0357, 0.0387]}
    color: [0.92, 0.92, 0.88]
    lines_of_sight: [[0.707107, -0.707107, 0], [-0.707107, -0.707107, 0], [0, -0.707107, 0.707107], [0, -0.707107, -0.707107]]
    detection_runtime: 3
  - name: "PlateDeep"
    box: {min: [-0.1145, -0.0101, -0.1145], max: [0.1145, 0.0219, 0.1145]}
    color: [0.55, 0.75, 0.95]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
  - name: "marker_1"
    box: {min: [-0.0323, -0.0034, -0.1108], max: [0.1101, 0.0155, 0.0317]}
    color: [0.9, 0.6, 0.2]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
  - name: "marker_2"
    box: {min: [-0.032, -0.0135, -0.1219], max: [0.1219, 0.0155, 0.032]}
    color: [0.85, 0.8, 0.25]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
  - name: "marker_3"
    box: {min: [-0.0298, -0.0019, -0.0305], max: [0.0797, 0.0127, 0.079]}
    color: [0.45, 0.75, 0.3]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
  - name: "marker_4"
    box: {min: [-0.032, -0.0135, -0.1219], max: [0.1219, 0.0155, 0.032]}
    color: [0.25, 0.65, 0.6]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
  - name: "marker_5"
    box: {min: [-0.032, -0.0035, -0.1323], max: [0.1237, 0.0155, 0.032]}
    color: [0.3, 0.45, 0.85]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
  - name: "marker_6"
    box: {min: [-0.032, -0.0035, -0.1323], max: [0.1237, 0.0155, 0.032]}
    color: [0.6, 0.35, 0.8]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
robot:
  radius: 0.33
  wheel_base: 0.45
  max_linear_speed: 0.5
  max_angular_speed: 60
  max_linear_accel: 0.5
  max_angular_accel: 90
  ptu: {pan: [-20, 20], tilt: [-45, 25], pan_speed: 50, tilt_speed: 50}
  camera: {ptu_position: [0, 0, 1.45], pivot_offset: [0, 0, 0.04],
           stereo_baseline: 0.153, fovx: 30, fovy: 20, ncp: 0.4, fcp: 1.5}
scenes:
  - name: "gedeck"
    recording: {file: "../tests/data/asr-recordings/story_1/gedeck_rotated_normalized_marker_3_hillclimbing_optimized_mild.sqlite", pattern: "gedeck"}
constellations:
  - number: 1
    description: "gedeck at recorded set 111, turned and lifted into a z-up frame (the recording's is not); the robot starts in front of marker_6/052052051100"
    robot_start: {x: 1.047262, y: 1.916473, heading: 2.745, pan: -16.2835, tilt: -35.0483}
    present: ["gedeck"]
    objects:
      - {type: "Cup", id: "011021054100", position: [2.137101, 1.894518, 0.76215],
         orientation: [0.69574, -0.523284, 0.352965, -0.342834]}
      - {type: "PlateDeep", id: "018054024100", position: [1.887253, 1.762054, 0.750794],
         orientation: [0.628965, -0.597604, 0.337556, -0.365141]}
      - {type: "marker_1", id: "052052051100", position: [2.150636, 1.658722, 0.757993],
         orientation: [0.342776, -0.362071, -0.605804, 0.620009]}
      - {type: "marker_2", id: "052052051100", position: [1.651835, 1.718292, 0.734569],
         orientation: [0.395266, -0.281579, -0.596884, 0.638912]}
      - {type: "marker_3", id: "052052051100", position: [1.886687, 1.933988, 0.739029],
         orientation: [0.586714, -0.638278, 0.333924, -0.36995]}
      - {type: "marker_4", id: "052052051100", position: [1.732618, 1.776319, 0.737205],
         orientation: [0.361533, -0.293823, -0.605678, 0.645071]}
      - {type: "marker_5", id: "052052051100", position: [2.025428, 1.678457, 0.746432],
         orientation: [0.35961, -0.345304, -0.599006, 0.626608]}
      - {type: "marker_6", id: "052052051100", position: [2.069852, 1.600695, 0.755357],
         orientation: [0.292465, -0.393379, -0.615873, 0.61678]}
parameters:
  seed: 1

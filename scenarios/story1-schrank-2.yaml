# Generated from a recording of the original ASR system by
#   asr scenario from-recording tests/data/asr-recordings/story_1/gedeck_schrank_2_rotated_normalized_map.sqlite -o scenarios/story1-schrank-2.yaml
# Do not edit: regenerate it. The world (tables, shelves, racks, room) is inferred from
# where the recorded objects stand; constellation k holds pattern k's objects at one
# recorded set (docs/recordings.md).
name: "story1-schrank-2"
world:
  room: {size: [3.74, 1.95, 2.6]}
  boundary_walls: true
  wall_thickness: 0.1
  objects_may_overlap: true
  furniture:
    - {name: "shelf_1", kind: shelf, position: [1.872042, 1.725952, 0], yaw: -90, size: [0.44, 0.734627, 1.648829],
       levels: [0.577484, 0.846737, 1.178298, 1.484264], color: [0.8, 0.8, 0.78]}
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
  - name: "marker_0"
    box: {min: [-0.0298, -0.0019, -0.0305], max: [0.0797, 0.0127, 0.079]}
    color: [0.85, 0.35, 0.3]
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
  - name: "Gedeck_Schrank_2"
    recording: {file: "../tests/data/asr-recordings/story_1/gedeck_schrank_2_rotated_normalized_map.sqlite", pattern: "Gedeck_Schrank_2"}
constellations:
  - number: 1
    description: "Gedeck_Schrank_2 at recorded set 102; the robot starts in front of marker_6/052052051100"
    robot_start: {x: 1.988343, y: 0.715579, heading: 90.1585, pan: -1.7937, tilt: -31.0643}
    present: ["Gedeck_Schrank_2"]
    objects:
      - {type: "Cup", id: "011021054100", position: [1.769951, 1.649828, 1.217047],
         orientation: [0.6986, -0.715511, 0.001217, 0.001217]}
      - {type: "PlateDeep", id: "018054024100", position: [2.054723, 1.685302, 0.60551],
         orientation: [0.698639, -0.715447, 0.004363, 0.004363]}
      - {type: "marker_0", id: "052052051100", position: [1.815038, 1.565356, 1.519289],
         orientation: [0.998868, -0.036284, 0.011616, -0.028483]}
      - {type: "marker_1", id: "052052051100", position: [1.674473, 1.618783, 0.887841],
         orientation: [0.237901, -0.306573, -0.648682, 0.654697]}
      - {type: "marker_2", id: "052052051100", position: [1.803422, 1.613801, 0.887113],
         orientation: [0.263321, -0.255683, -0.648259, 0.667119]}
      - {type: "marker_3", id: "052052051100", position: [2.067156, 1.641346, 0.882495],
         orientation: [0.637504, -0.646141, -0.301946, 0.291408]}
      - {type: "marker_4", id: "052052051100", position: [1.852083, 1.668543, 0.881938],
         orientation: [0.273915, -0.203658, -0.626804, 0.700436]}
      - {type: "marker_5", id: "052052051100", position: [1.965713, 1.633773, 0.887369],
         orientation: [0.282203, -0.270721, -0.624833, 0.675762]}
      - {type: "marker_6", id: "052052051100", position: [2.013244, 1.674352, 0.887963],
         orientation: [0.224935, -0.319083, -0.647296, 0.654675]}
parameters:
  seed: 1

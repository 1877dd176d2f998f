# Generated from a recording of the original ASR system by
#   asr scenario from-recording tests/data/asr-recordings/story_1/story_1.sqlite -o scenarios/kitchen.yaml
# Do not edit: regenerate it. The world (tables, shelves, racks, room) is inferred from
# where the recorded objects stand; constellation k holds pattern k's objects at one
# recorded set (docs/recordings.md).
name: "kitchen"
world:
  room: {size: [7.11, 5.71, 2.6]}
  boundary_walls: true
  wall_thickness: 0.1
  objects_may_overlap: true
  furniture:
    - {name: "table_1", kind: table, position: [1.909433, 3.317402, 0], yaw: 0, size: [0.811528, 0.496716, 0.69916], color: [0.62, 0.47, 0.33]}
    - {name: "shelf_1", kind: shelf, position: [3.202042, 5.485952, 0], yaw: -90, size: [0.44, 0.734627, 1.648829],
       levels: [0.577484, 0.846737, 1.178298, 1.484264], color: [0.8, 0.8, 0.78]}
    - {name: "table_2", kind: table, position: [5.257808, 1.843285, 0], yaw: 0, size: [0.692675, 0.676316, 0.742955], color: [0.62, 0.47, 0.33]}
    - {name: "rack_1", kind: rack, position: [5.257808, 1.843285, 0.742955], yaw: 0, size: [0.632675, 0.616316, 0.388654], color: [0.72, 0.74, 0.78]}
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
  - name: "marker_0"
    box: {min: [-0.0298, -0.0019, -0.0305], max: [0.0797, 0.0127, 0.079]}
    color: [0.85, 0.35, 0.3]
    lines_of_sight: [[0, -1, 0]]
    detection_runtime: 3
  - name: "marker_9"
    box: {min: [-0.0677, -0.1548, -0.0905], max: [0.0982, 0.0086, 0.0244]}
    color: [0.8, 0.4, 0.6]
    lines_of_sight: [[0, 1, 0]]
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
  - name: "Gedeck_Ende"
    recording: {file: "../tests/data/asr-recordings/story_1/story_1.sqlite", pattern: "Gedeck_Ende"}
  - name: "gedeck"
    recording: {file: "../tests/data/asr-recordings/story_1/story_1.sqlite", pattern: "gedeck"}
  - name: "Gedeck_Schrank_2"
    recording: {file: "../tests/data/asr-recordings/story_1/story_1.sqlite", pattern: "Gedeck_Schrank_2"}
  - name: "Spuelkorb_3"
    recording: {file: "../tests/data/asr-recordings/story_1/story_1.sqlite", pattern: "Spuelkorb_3"}
constellations:
  - number: 1
    description: "Gedeck_Ende at recorded set 219; the robot starts in front of marker_6/052052051100"
    robot_start: {x: 1.015098, y: 3.515064, heading: 2.745, pan: -16.2835, tilt: -35.6225}
    present: ["Gedeck_Ende", "gedeck"]
    objects:
      - {type: "Cup", id: "011021054100", position: [2.064052, 3.449462, 0.757207],
         orientation: [0.72841, -0.684704, 0.017297, 0.017297]}
      - {type: "PlateDeep", id: "018054024100", position: [1.861257, 3.265741, 0.735691],
         orientation: [0.714279, -0.699834, 0.004306, 0.004306]}
      - {type: "marker_1", id: "052052051100", position: [2.106124, 3.237774, 0.739885],
         orientation: [0.29366, -0.25917, -0.623554, 0.676591]}
      - {type: "marker_2", id: "052052051100", position: [1.66075, 3.189959, 0.73187],
         orientation: [-0.266078, 0.300919, 0.680589, -0.612738]}
      - {type: "marker_3", id: "052052051100", position: [1.836784, 3.416, 0.735521],
         orientation: [0.609752, -0.699032, 0.249961, -0.277627]}
      - {type: "marker_4", id: "052052051100", position: [1.697767, 3.240543, 0.727131],
         orientation: [-0.262664, 0.332322, 0.665508, -0.614548]}
      - {type: "marker_5", id: "052052051100", position: [2.005456, 3.237511, 0.739721],
         orientation: [0.309445, -0.276785, -0.626037, 0.660085]}
      - {type: "marker_6", id: "052052051100", position: [2.053165, 3.196469, 0.738894],
         orientation: [-0.229385, 0.313972, 0.656369, -0.646517]}
  - number: 2
    description: "gedeck at recorded set 111; the robot starts in front of Cup/011021054100"
    robot_start: {x: 1.037092, y: 3.813152, heading: -14.1117, pan: -4.3018, tilt: -33.3994}
    present: ["Gedeck_Ende", "gedeck"]
    objects:
      - {type: "Cup", id: "011021054100", position: [2.090657, 3.464879, 0.756664],
         orientation: [0.795075, -0.60651, 0, 0.001539]}
      - {type: "PlateDeep", id: "018054024100", position: [1.883077, 3.272747, 0.750741],
         orientation: [0.728112, -0.685456, 0, 0.001919]}
      - {type: "marker_1", id: "052052051100", position: [2.164162, 3.24121, 0.742403],
         orientation: [0.279504, -0.25916, -0.649911, 0.657517]}
      - {type: "marker_2", id: "052052051100", position: [1.666348, 3.169995, 0.74293],
         orientation: [0.327477, -0.179209, -0.629639, 0.68132]}
      - {type: "marker_3", id: "052052051100", position: [1.837688, 3.438664, 0.745991],
         orientation: [0.632542, -0.674981, 0.268026, -0.26917]}
      - {type: "marker_4", id: "052052051100", position: [1.729501, 3.246795, 0.744428],
         orientation: [0.293662, -0.190622, -0.640863, 0.683169]}
      - {type: "marker_5", id: "052052051100", position: [2.037678, 3.228102, 0.737066],
         orientation: [0.294879, -0.242986, -0.640697, 0.665967]}
      - {type: "marker_6", id: "052052051100", position: [2.101009, 3.16441, 0.740905],
         orientation: [-0.230838, 0.289806, 0.665122, -0.648336]}
  - number: 3
    description: "Gedeck_Schrank_2 at recorded set 102; the robot starts in front of marker_1/052052051100"
    robot_start: {x: 3.31031, y: 4.74548, heading: 114.0612, pan: -0.207, tilt: -39.5911}
    present: ["Gedeck_Schrank_2"]
    objects:
      - {type: "Cup", id: "011021054100", position: [3.099951, 5.409828, 1.217047],
         orientation: [0.6986, -0.715511, 0.001217, 0.001217]}
      - {type: "PlateDeep", id: "018054024100", position: [3.384723, 5.445302, 0.60551],
         orientation: [0.698639, -0.715447, 0.004363, 0.004363]}
      - {type: "marker_0", id: "052052051100", position: [3.145038, 5.325356, 1.519289],
         orientation: [0.998868, -0.036284, 0.011616, -0.028483]}
      - {type: "marker_1", id: "052052051100", position: [3.004473, 5.378783, 0.887841],
         orientation: [0.237901, -0.306573, -0.648682, 0.654697]}
      - {type: "marker_2", id: "052052051100", position: [3.133422, 5.373801, 0.887113],
         orientation: [0.263321, -0.255683, -0.648259, 0.667119]}
      - {type: "marker_3", id: "052052051100", position: [3.397156, 5.401346, 0.882495],
         orientation: [0.637504, -0.646141, -0.301946, 0.291408]}
      - {type: "marker_4", id: "052052051100", position: [3.182083, 5.428543, 0.881938],
         orientation: [0.273915, -0.203658, -0.626804, 0.700436]}
      - {type: "marker_5", id: "052052051100", position: [3.295713, 5.393773, 0.887369],
         orientation: [0.282203, -0.270721, -0.624833, 0.675762]}
      - {type: "marker_6", id: "052052051100", position: [3.343244, 5.434352, 0.887963],
         orientation: [0.224935, -0.319083, -0.647296, 0.654675]}
  - number: 4
    description: "Spuelkorb_3 at recorded set 116; the robot starts in front of PlateDeep/054042013100"
    robot_start: {x: 3.831487, y: 2.549128, heading: -28.2243, pan: 4.9914, tilt: -24.5693}
    present: ["Spuelkorb_3"]
    objects:
      - {type: "Cup", id: "011021054100", position: [5.171677, 1.78392, 0.796918],
         orientation: [0.677976, -0.670449, 0.213127, 0.213127]}
      - {type: "PlateDeep", id: "018054024100", position: [5.152119, 1.676379, 0.875546],
         orientation: [0.706629, -0.597757, -0.267734, -0.267734]}
      - {type: "PlateDeep", id: "054042013100", position: [5.082044, 2.014098, 0.875053],
         orientation: [-0.480121, 0.847862, 0.159081, 0.159081]}
      - {type: "marker_1", id: "052052051100", position: [5.405363, 1.649106, 0.994962],
         orientation: [0.92651, -0.044961, 0.323838, 0.186243]}
      - {type: "marker_2", id: "052052051100", position: [5.365383, 1.633055, 1.056086],
         orientation: [0.91827, -0.052978, 0.317201, 0.230993]}
      - {type: "marker_3", id: "052052051100", position: [5.206138, 1.78889, 0.864361],
         orientation: [0.166168, 0.557682, 0.737141, -0.343514]}
      - {type: "marker_4", id: "052052051100", position: [5.456902, 1.667503, 1.034702],
         orientation: [0.881078, -0.072182, 0.454334, 0.109872]}
      - {type: "marker_5", id: "052052051100", position: [5.327023, 1.693549, 1.023869],
         orientation: [0.679981, 0.271076, 0.247718, -0.634649]}
      - {type: "marker_6", id: "052052051100", position: [5.420085, 1.65626, 1.085747],
         orientation: [0.89976, -0.044971, 0.404604, 0.15718]}
      - {type: "marker_9", id: "052052051100", position: [5.389293, 1.836143, 0.963645],
         orientation: [0.529203, -0.479437, -0.482127, -0.50758]}
parameters:
  seed: 1

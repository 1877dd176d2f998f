# Every key of scenario format v1 (docs/scenario-format.md shows this file annotated).
name: kitchen_demo
world:
  room: {size: [8.0, 6.0, 2.6]}
  boundary_walls: true
  wall_thickness: 0.12
  walls:
    - {from: [3, 0], to: [3, 2.5], thickness: 0.1, height: 2.5}
    - {from: [5, 6], to: [5, 4]}
  furniture:
    - {name: table_1, kind: table, position: [2.0, 3.0], yaw: 90, size: [1.2, 0.8, 0.75],
       color: [0.6, 0.45, 0.3]}
    - {name: shelf_1, kind: shelf, position: [6.0, 0.3, 0.0], size: [1.0, 0.4, 1.8],
       levels: [0.4, 0.8, 1.2], color: [0.5, 0.5, 0.5, 1.0]}
    - {name: crate, position: [7.0, 5.0], rpy: [0, 0, 45], size: [0.5, 0.5, 0.5]}
    - {name: sideboard, kind: mesh, position: [4.0, 5.5], orientation: [1, 0, 0, 0],
       mesh: meshes/triangle.obj}
object_types:
  - name: cup
    mesh: meshes/triangle.obj
    size: [0.08, 0.08, 0.10]
    color: [0.9, 0.9, 0.9]
    lines_of_sight: [[1, 0, 0], [0.7071068, 0.7071068, 0]]
    detection_runtime: 3.0
  - {name: tea_box, size: [0.15, 0.07, 0.2], color: [0.4, 0.2, 0.6, 1.0]}
  - {name: plate, box: {min: [-0.11, -0.01, -0.11], max: [0.11, 0.02, 0.11]}}
robot:
  radius: 0.35
  wheel_base: 0.5
  max_linear_speed: 0.5
  max_angular_speed: 60
  max_linear_accel: 0.5
  max_angular_accel: 90
  ptu: {pan: [-20, 20], tilt: [-45, 25], pan_speed: 50, tilt_speed: 50}
  camera: {ptu_position: [0, 0, 1.425], pivot_offset: [0, 0, 0.06], stereo_baseline: 0.153,
           fovx: 30, fovy: 20, ncp: 0.4, fcp: 1.5}
scenes:
  - name: breakfast
    objects:
      - type: cup
        id: "1"
        trajectory:
          - {position: [2.0, 3.0, 0.80], yaw: 30}
          - {position: [2.1, 3.0, 0.80], yaw: 30}
      - type: tea_box
        trajectory:
          - {position: [6.0, 0.3, 0.80], orientation: [1, 0, 0, 0]}
          - {position: [6.0, 0.3, 1.20], orientation: [1, 0, 0, 0]}
  - name: tea_on_shelf
    objects:
      - type: tea_box
        slide_square: {position: [6.0, 0.3, 0.8], yaw: 0, side: 0.10, samples: 16,
                       heights: [0.8, 1.2]}
  - name: from_recording
    recording: {file: recordings/placeholder.sqlite, pattern: gedeck}
constellations:
  - number: 1
    description: "as demonstrated"
    robot_start: {x: 1.0, y: 1.0, heading: 90, pan: 0, tilt: 0}
    objects:
      - {type: cup, id: "1", position: [2.0, 3.0, 0.8], orientation: [1, 0, 0, 0]}
      - {type: tea_box, position: [6.0, 0.3, 1.2], yaw: 180}
  - number: 2
    robot_start: {x: 7.0, y: 3.0, heading: -90}
    objects: []
parameters:
  seed: 7
  recognition: {sensitivity: 0.5, max_orientation_deviation: 45, rater: apo}
  nbv: {sphere_samples: 384, hex_radius: 0.15, epsilon: 0.01, max_iterations: 20,
        normal_angle_threshold: 45, update_angle_threshold: 45,
        omega_utility: 60, omega_pan: 1, omega_tilt: 1, omega_rotation: 10, omega_base: 135,
        omega_recognition: 10, sigma_base: 2.0, box_rule: halved_area}
  state_machine: {min_utility_for_moving: 0.1, too_many_deactivated_ratio: 0.8,
                  required_scene_confidence: 0.85, max_views: 50, time_limit: 3600,
                  filter_viewports: false, viewport_distance: 0.2, viewport_angle: 20,
                  remaining_attempts: 2, instance_selection: resampling,
                  importance_resampled_size: 10, prediction_generation_factor: 1.5,
                  prediction_orientation_error: 4, widening_steps: 3, place_on_support: false,
                  support_distance: 0.25, direct_search: false, direct_search_radius: 0.4,
                  occlusion_by_found_objects: false, nbv_retries: 1, seen_test: centre,
                  update_fallback: nbv}
  render: {width: 640, height: 480, overview_eye: [4, -2, 5], overview_target: [4, 3, 0],
           overview_fovy: 50, overview_framing: room, camera_width: 320}

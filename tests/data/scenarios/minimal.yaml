# A small valid scenario: the required sections, one mesh type, generated and listed
# demonstrations. tests/sim/io/scenario/scenario_loader_test.cpp checks the values it loads to.
world:
  room: {size: [8.0, 6.0, 2.6]}
object_types:
  - name: cup
    mesh: meshes/../meshes/triangle.obj
    color: [0.9, 0.8, 0.7]
  - name: plate
    size: [0.2, 0.2, 0.02]
    lines_of_sight: [[0, 0, 1], [0.7071068, 0.7071068, 0]]
    detection_runtime: 2.5
robot:
  max_angular_speed: 90
  ptu: {pan: [-60, 60]}
scenes:
  - name: breakfast
    objects:
      - type: cup
        id: 1
        slide_square: {position: [2.0, 3.0, 0.8], yaw: 90, side: 0.1, samples: 10, heights: [0.8, 1.2]}
      - type: plate
        slide_square: {position: [2.2, 3.0, 0.75], side: 0.2, samples: 10}
  - name: listed
    objects:
      - type: cup
        trajectory:
          - {position: [1, 2, 0.75], yaw: 30}
          - {position: [1.1, 2, 0.75], rpy: [0, 0, 30]}
constellations:
  - number: 2
    description: "as demonstrated"
    robot_start: {x: 1.0, y: 1.5, heading: 270, pan: 10, tilt: -30}
    objects:
      - {type: cup, id: 1, position: [2.0, 3.0, 0.8], rpy: [90, 0, 0]}
      - {type: plate, position: [2.2, 3.0, 0.75], orientation: [0.7071068, 0, 0, 0.7071068]}

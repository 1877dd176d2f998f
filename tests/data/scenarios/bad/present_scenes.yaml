# `present` must list scene names of the scenario, each once, as a list.
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
scenes:
  - name: breakfast
    objects:
      - type: cup
        trajectory: [{position: [2, 2, 0.8]}]
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    present: [breakfast, brekfast]  # expect: constellations[0].present[1] | unknown scene 'brekfast'
    objects:
      - {type: cup, position: [2, 2, 0.8]}
  - number: 2
    robot_start: {x: 1, y: 1}
    present: breakfast  # expect: constellations[1].present | list
    objects: []
  - number: 3
    robot_start: {x: 1, y: 1}
    present: [breakfast, breakfast]  # expect: constellations[2].present[1] | duplicate
    objects: []

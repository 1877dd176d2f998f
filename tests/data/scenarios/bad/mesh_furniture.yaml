# Furniture of kind mesh with a size and without a mesh file.
world:
  room: {size: [8, 6, 2.6]}
  furniture:
    - {name: sideboard, kind: mesh, position: [1, 1],  # expect: world.furniture[0].mesh | missing
       size: [1, 1, 1]}  # expect: world.furniture[0].size | not allowed
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}

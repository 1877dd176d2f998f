# The Cup and the PlateDeep of one set of story_1's gedeck recording (the Cup is recorded_poses
# row 1761); both are stored normalised (qy = 0; docs/original-system.md, Rotation-invariant objects).
objects:
  - {type: Cup, id: "011021054100", position: [-1.3093, 0.7549, 0.7567], orientation: [0.7746, -0.6324, 0.0, -0.0110]}
  - {type: PlateDeep, id: "018054024100", position: [-1.5169, 0.5627, 0.7507], orientation: [0.7259, -0.6878, 0.0, 0.0031]}

# Object types of the original ASR system's story_1 recordings, for `asr scenario from-recording`
# (docs/recordings.md; used when --types is not given).
#
# Boxes: the axis-aligned bounding boxes of the original object database's meshes, in each
# object's own frame, metres. The original's objects have their origin inside them and their -y
# axis up (their recorded orientations turn y to world -z), so these boxes are not centred on the
# origin and their lowest point in the world is their +y face: the `box` key keeps that exact.
#
# Lines of sight (unit vectors in the object frame, paper Sec. VI-B; a view is favourable within
# simulation.detection.favourable_angle, 63.4 deg by default, of one of them):
# - Cup: a body of revolution about y, recognised from any side and from above; four lines 45 deg
#   above the rim's plane (-y is up) at 90 deg steps of azimuth cover every azimuth and every
#   elevation from below the rim's plane up to the top view.
# - PlateDeep: a flat dish, recognised by its rim and well from above only: -y (up) alone, so a
#   view must look down on it by at least 27 deg; edge-on it is a thin line.
# - marker_*: flat printed markers (their boxes are 2-3 cm thin in y) found by a marker detector
#   that needs to see the printed face: -y alone. The face is at y = 0 and the backing reaches
#   to +y (about 15 mm against 2-13 mm to -y), so the face looks along -y; lying on a table
#   (-y up) they face the ceiling. marker_0 has no usable mesh in the
#   original database and is given marker_3's box, as the recordings suggest (same mount).
# - marker_9: the marker on the crockery basket: the basket's body lies on its -y side (the box
#   reaches 15 cm to -y and 9 mm to +y), so the printed face looks outwards along +y: +y alone.
# Colours only tell the objects apart in the pictures.
object_types:
  - name: Cup
    box: {min: [-0.0389, -0.0545, -0.0387], max: [0.0389, 0.0357, 0.0387]}
    color: [0.92, 0.92, 0.88]
    lines_of_sight: [[0.7071068, -0.7071068, 0], [-0.7071068, -0.7071068, 0],
                     [0, -0.7071068, 0.7071068], [0, -0.7071068, -0.7071068]]
  - name: PlateDeep
    box: {min: [-0.1145, -0.0101, -0.1145], max: [0.1145, 0.0219, 0.1145]}
    color: [0.55, 0.75, 0.95]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_0
    box: {min: [-0.0298, -0.0019, -0.0305], max: [0.0797, 0.0127, 0.0790]}
    color: [0.85, 0.35, 0.3]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_1
    box: {min: [-0.0323, -0.0034, -0.1108], max: [0.1101, 0.0155, 0.0317]}
    color: [0.9, 0.6, 0.2]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_2
    box: {min: [-0.0320, -0.0135, -0.1219], max: [0.1219, 0.0155, 0.0320]}
    color: [0.85, 0.8, 0.25]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_3
    box: {min: [-0.0298, -0.0019, -0.0305], max: [0.0797, 0.0127, 0.0790]}
    color: [0.45, 0.75, 0.3]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_4
    box: {min: [-0.0320, -0.0135, -0.1219], max: [0.1219, 0.0155, 0.0320]}
    color: [0.25, 0.65, 0.6]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_5
    box: {min: [-0.0320, -0.0035, -0.1323], max: [0.1237, 0.0155, 0.0320]}
    color: [0.3, 0.45, 0.85]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_6
    box: {min: [-0.0320, -0.0035, -0.1323], max: [0.1237, 0.0155, 0.0320]}
    color: [0.6, 0.35, 0.8]
    lines_of_sight: [[0, -1, 0]]
  - name: marker_9
    box: {min: [-0.0677, -0.1548, -0.0905], max: [0.0982, 0.0086, 0.0244]}
    color: [0.8, 0.4, 0.6]
    lines_of_sight: [[0, 1, 0]]

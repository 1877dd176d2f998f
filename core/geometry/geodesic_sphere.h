#pragma once
// Directions on a tessellated sphere (paper Sec. I footnote 1: the uninformed search turns the
// camera to "a set of views, lying on a tessellated sphere"): the vertices of a geodesic
// icosphere, made by cutting every face of a regular icosahedron into frequency^2 triangles and
// pushing the new vertices out onto the unit sphere. frequency f gives 10 f^2 + 2 directions,
// neighbours about kIcosahedronEdgeAngle / f apart. The icosahedron is the one with vertices at
// the cyclic permutations of (0, +-1, +-phi), so the set is symmetric under flipping any axis
// (left/right and up/down look alike).

#include <vector>

#include <Eigen/Core>

namespace asr {

// The angle between neighbouring vertices of the icosahedron, rad (about 63.43 deg).
inline constexpr double kIcosahedronEdgeAngle = 1.1071487177940904;

// Unit directions of the geodesic sphere of `frequency` (>= 1), without duplicates, sorted
// lexicographically by (x, y, z) so the order does not depend on the construction. Throws
// std::invalid_argument for frequency < 1.
std::vector<Eigen::Vector3d> geodesicSphere(int frequency);

// The smallest frequency whose neighbour spacing (edge angle / frequency) is at most `spacing`
// (rad, > 0). Throws std::invalid_argument for a non-positive or non-finite spacing.
int geodesicFrequencyFor(double spacing);

}  // namespace asr

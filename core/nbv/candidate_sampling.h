#pragma once
// Candidate views of the NBV search (paper Sec. VI-C): camera orientations from a golden-angle
// spiral on the unit sphere (getSpiralApprox, Algo. 1 line 1; docs/original-system.md, NBV
// orientations) and robot positions from a hexagon grid around the best position so far
// (getHexGrid, Algo. 2 line 1; NBV candidate positions).

#include <vector>

#include <Eigen/Core>

#include "core/robot/robot_description.h"

namespace asr::nbv {

// One camera orientation: view direction (cos t cos a, cos t sin a, sin t), no roll.
struct OrientationSample {
  double azimuth = 0;  // rad, (-pi, pi]
  double tilt = 0;     // rad, latitude of the view direction
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
};

// The golden-angle spiral: point i has z = 1 - 1/n - 2i/n and longitude i * pi (3 - sqrt 5).
// Unlike the original, the view direction is the spiral point itself (not mirrored in z).
std::vector<OrientationSample> spiralOrientations(int n);

// Those of `spiralOrientations(n)` whose tilt is in [tilt_min, tilt_max] (pan is free: the base
// rotation absorbs it). 217 of 384 for the PTU's -45 .. 25 deg.
std::vector<OrientationSample> reachableOrientations(int n, const PanTiltUnit& ptu);

// The hexagon radius of step `contractor` c: r = c^exponent * R.
double hexRadius(double contractor, double hex_radius, double exponent);

// Hexagon-grid positions around `centre` (NBV candidate positions): r = hexRadius(c), h = r cos 30,
// span = max(ceil(c W / (2h)), ceil(c H / (4r))) for map size (W, H); for x in [-span, span),
// y in [-span, span] the two vertices (2hx + o, 1.5ry +- 0.5r), o = h for even |y|, else 0.
// `centre` itself comes first. Appends to `out` (cleared first) so callers can reuse storage.
void hexGrid(const Eigen::Vector2d& centre, double contractor, double hex_radius, double exponent,
             const Eigen::Vector2d& map_size, std::vector<Eigen::Vector2d>& out);

// The same lattice (radius r, aligned to `anchor`) over the whole box [lo, hi]: the exhaustive
// reference's positions.
void hexLatticeOver(const Eigen::Vector2d& anchor, double r, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi, std::vector<Eigen::Vector2d>& out);

// The Doubling rule's grid (nbv_parameters.h): `centre` first, then the lattice of radius r
// aligned to `centre` over the box [lo, hi]. Appends to `out` (cleared first).
void hexGridInBox(const Eigen::Vector2d& centre, double r, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi, std::vector<Eigen::Vector2d>& out);

}  // namespace asr::nbv

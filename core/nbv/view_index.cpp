#include "core/nbv/view_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/camera_convention.h"
#include "core/robot/inverse_kinematics.h"

namespace asr::nbv {
namespace {

constexpr double kBandGrowth = 1.25;

// The unit direction through (u, v) on face `face` (axis = face / 2, sign from face % 2).
Eigen::Vector3d faceDirection(int face, double u, double v) {
  Eigen::Vector3d d;
  const int axis = face / 2;
  const double sign = face % 2 ? -1.0 : 1.0;
  d[axis] = sign;
  d[(axis + 1) % 3] = u;
  d[(axis + 2) % 3] = v;
  return d.normalized();
}

// The parameters, validated before any member is built from them.
const NbvParameters& validated(const NbvParameters& p) {
  requireValid(p);
  return p;
}

double angleBetweenUnit(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The patch [u0, u1] x [v0, v1] of face 0: its centre direction and its angular radius (to the
// farthest corner). The other faces' patches are images of these under axis permutations.
struct FacePatch {
  Eigen::Vector3d centre;
  double radius = 0;
};

FacePatch facePatch(double u0, double u1, double v0, double v1) {
  FacePatch p{faceDirection(0, 0.5 * (u0 + u1), 0.5 * (v0 + v1)), 0.0};
  for (double u : {u0, u1})
    for (double v : {v0, v1})
      p.radius = std::max(p.radius, angleBetweenUnit(p.centre, faceDirection(0, u, v)));
  return p;
}

}  // namespace

ViewIndex::ViewIndex(const NbvParameters& params)
    : params_(validated(params)),
      orientations_(reachableOrientations(params_.sphere_samples, params_.ptu)),
      side_shape_(0.5 * std::min(params_.frustum.fovx, params_.frustum.fovy)),
      normal_shape_(params_.normal_angle_threshold),
      depth_shape_(0.5 * std::abs(params_.frustum.fcp - params_.frustum.ncp)) {
  if (orientations_.empty())
    throw std::invalid_argument("no camera orientation is reachable within the PTU's tilt limits");
  // Pivot frames and heights.
  double z_min = 1e300, z_max = -1e300;
  for (const auto& o : orientations_) {
    Frame f;
    f.R_WP = panTiltRotation(o.azimuth, o.tilt).linear();
    f.z = pivotHeight(params_.mount, o.tilt);
    z_min = std::min(z_min, f.z);
    z_max = std::max(z_max, f.z);
    frames_.push_back(f);
  }
  z_ref_ = 0.5 * (z_min + z_max);
  for (auto& f : frames_) {
    f.dz = f.z - z_ref_;
    dz_max_ = std::max(dz_max_, std::abs(f.dz));
  }
  const auto& fr = params_.frustum;
  tan_half_fovx_ = std::tan(0.5 * fr.fovx);
  tan_half_fovy_ = std::tan(0.5 * fr.fovy);
  camera_offset_ = dz_max_ + 0.5 * params_.mount.stereo_baseline;
  reach_ = camera_offset_ + fr.fcp * std::sqrt(1 + tan_half_fovx_ * tan_half_fovx_ +
                                               tan_half_fovy_ * tan_half_fovy_);
  d0_ = std::max(fr.ncp - camera_offset_, 1e-9);
  counts_needed_ = params_.aggregation == Aggregation::MeanTimesInverseCost;
  for (double d = d0_; d <= reach_; d *= kBandGrowth) band_lo_.push_back(d);
  // The pivots of all orientations lie within dz_max of the reference height, so each pivot's
  // ray to a pose at distance >= band_lo is within asin(dz_max / band_lo) of the reference
  // point's ray: a pose whose every line is further than threshold + that angle from the
  // reference ray has un = 0 in every orientation of the position.
  lines_prefilter_ =
      params_.line_reference == LineReference::Ray && params_.use_orientation_utility;
  for (double lo : band_lo_) {
    const double slack = dz_max_ < lo ? std::asin(dz_max_ / lo) : kPi;
    const double limit = params_.normal_angle_threshold + slack + 1e-9;
    line_skip_cos_.push_back(limit >= kPi ? -2.0 : std::cos(limit));
  }
  buildLists();
}

bool ViewIndex::compatibleWith(const NbvParameters& p) const {
  const NbvParameters& a = params_;
  return a.frustum.fovx == p.frustum.fovx && a.frustum.fovy == p.frustum.fovy &&
         a.frustum.ncp == p.frustum.ncp && a.frustum.fcp == p.frustum.fcp &&
         a.mount.stereo_baseline == p.mount.stereo_baseline && a.stereo_mode == p.stereo_mode &&
         a.ptu.pan_min == p.ptu.pan_min && a.ptu.pan_max == p.ptu.pan_max &&
         a.ptu.tilt_min == p.ptu.tilt_min && a.ptu.tilt_max == p.ptu.tilt_max &&
         a.mount.ptu_position_R == p.mount.ptu_position_R &&
         a.mount.pivot_offset_T == p.mount.pivot_offset_T && a.sphere_samples == p.sphere_samples &&
         a.normal_angle_threshold == p.normal_angle_threshold &&
         a.line_reference == p.line_reference && a.use_side_utility == p.use_side_utility &&
         a.use_orientation_utility == p.use_orientation_utility && a.aggregation == p.aggregation;
}

// Cube map lists, one per (direction cell, distance band). Counting the poses of a view (the
// paper's mean) needs the whole frustum; otherwise only the ua cone can hold utility. Both regions
// have their apex at the pivot, up to dz_max_ from the reference point, except that a single
// camera's frustum (stereo modes either, left, right) has its apex b/2 to the side. In mode both
// a pose within both cameras' frustums has |y| <= x tan(fovx / 2) - b/2 in the pivot frame, and
// in band b its x is at most X_b = min(fcp, band top + dz_max_), so it lies in the pivot's
// pyramid of horizontal half-width tan t_b = tan(fovx / 2) - b / (2 X_b): much narrower than the
// single camera's near the robot, where most of the pairs are.
ViewIndex::BandRegions ViewIndex::bandRegions() const {
  const auto& fr = params_.frustum;
  BandRegions r;
  r.need_frustum = counts_needed_ || !params_.use_side_utility;
  const bool narrowed = r.need_frustum && params_.stereo_mode == StereoMode::Both;
  const double offset = r.need_frustum && !narrowed ? camera_offset_ : dz_max_;
  const int bands = bandCount();
  r.tx.assign(bands, tan_half_fovx_);
  r.cone.resize(bands);
  r.margin.resize(bands);
  r.inv_nx.resize(bands);
  const double ty = tan_half_fovy_;
  for (int b = 0; b < bands; ++b) {
    const double top = b + 1 < bands ? band_lo_[b + 1] : reach_;
    if (narrowed)
      r.tx[b] =
          tan_half_fovx_ - 0.5 * params_.mount.stereo_baseline / std::min(fr.fcp, top + dz_max_);
    r.cone[b] = r.need_frustum ? std::atan(std::sqrt(std::max(r.tx[b], 0.0) * r.tx[b] + ty * ty))
                               : 0.5 * std::min(fr.fovx, fr.fovy);
    r.margin[b] = offset < band_lo_[b] ? std::asin(offset / band_lo_[b]) : kPi;
    // The side planes' inward normals in the pivot frame (x forward, y left, z up): y <= x t has
    // the unit normal (t, -1, 0) / sqrt(1 + t^2), and so on; a direction p's signed distances to
    // the four planes are at least (t |p_x| - |p_y|) / sqrt(1 + t^2) and (ty p_x - |p_z|) / ...
    r.inv_nx[b] = 1 / std::sqrt(1 + r.tx[b] * r.tx[b]);
  }
  r.inv_ny = 1 / std::sqrt(1 + ty * ty);
  return r;
}

// A cell's angular radius, and so its bounds, depend on (iu, iv) only: the six faces are images
// of one another under axis permutations and sign flips.
ViewIndex::CellBounds ViewIndex::cellBounds(const BandRegions& regions) const {
  constexpr int G = kCubeCells;
  const int bands = bandCount();
  CellBounds c;
  c.cos_limit.resize(static_cast<std::size_t>(G) * G * bands);
  c.plane_limit.resize(c.cos_limit.size());
  for (int iu = 0; iu < G; ++iu)
    for (int iv = 0; iv < G; ++iv) {
      const double radius = facePatch(-1 + 2.0 * iu / G, -1 + 2.0 * (iu + 1) / G, -1 + 2.0 * iv / G,
                                      -1 + 2.0 * (iv + 1) / G)
                                .radius;
      // Compared with one dot product per (cell, orientation); the extra 1e-7 rad keeps the
      // lists a superset of the exact bound (and covers the rounding of the symmetry).
      double* limits = &c.cos_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
      double* planes = &c.plane_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
      for (int b = 0; b < bands; ++b) {
        const double slack = regions.margin[b] + radius + 1e-7;
        const double limit = regions.cone[b] + slack;
        limits[b] = regions.tx[b] < 0 ? 2.0 : (limit >= kPi ? -2.0 : std::cos(limit));
        if (regions.tx[b] >= 0) c.widest_angle = std::max(c.widest_angle, limit);
        // The frustum is a rectangular pyramid, narrower than its circumscribed cone: a
        // direction within angle a of it lies within a of each of its four side half-spaces,
        // so its dot product with each inward unit normal is at least -sin(a).
        planes[b] = slack >= 0.5 * kPi ? -2.0 : -std::sin(slack);
      }
    }
  return c;
}

// Candidates per block of kBlock x kBlock cells: the orientations within the widest angle of
// some cell of the block, by one dot product with the block's centre (every cell centre lies
// within the block's radius of it), so a cell tests a few dozen orientations instead of all.
std::vector<std::vector<int>> ViewIndex::blockCandidates(double widest_angle) const {
  constexpr int G = kCubeCells;
  const int blocks = G / kBlock;
  std::vector<std::vector<int>> candidates_of(static_cast<std::size_t>(6) * blocks * blocks);
  for (int bu = 0; bu < blocks; ++bu)
    for (int bv = 0; bv < blocks; ++bv) {
      const double u0 = -1 + 2.0 * bu * kBlock / G, u1 = -1 + 2.0 * (bu + 1) * kBlock / G;
      const double v0 = -1 + 2.0 * bv * kBlock / G, v1 = -1 + 2.0 * (bv + 1) * kBlock / G;
      const double limit = widest_angle + facePatch(u0, u1, v0, v1).radius + 1e-7;
      const double cos_block = limit >= kPi ? -2.0 : std::cos(limit);
      for (int face = 0; face < 6; ++face) {
        const Eigen::Vector3d centre = faceDirection(face, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
        std::vector<int>& candidates = candidates_of[(face * blocks + bu) * blocks + bv];
        for (int q = 0; q < static_cast<int>(orientations_.size()); ++q) {
          const Eigen::Vector3d& a = orientations_[q].axis;
          if (a.x() * centre.x() + a.y() * centre.y() + a.z() * centre.z() >= cos_block)
            candidates.push_back(q);
        }
      }
    }
  return candidates_of;
}

void ViewIndex::buildLists() {
  constexpr int G = kCubeCells;
  const int bands = bandCount();
  const int blocks = G / kBlock;
  const double ty = tan_half_fovy_;
  const BandRegions regions = bandRegions();
  const CellBounds bounds = cellBounds(regions);
  const std::vector<std::vector<int>> candidates_of = blockCandidates(bounds.widest_angle);
  const auto cellCentre = [](int i) {
    return 0.5 * ((-1 + 2.0 * i / G) + (-1 + 2.0 * (i + 1) / G));
  };
  start_.assign(static_cast<std::size_t>(6 * G * G) * bands + 1, 0);
  items_.clear();
  items_.reserve(static_cast<std::size_t>(6 * G * G) * bands * 8);
  std::vector<std::vector<int>> band_lists(bands);
  for (int face = 0; face < 6; ++face)
    for (int iu = 0; iu < G; ++iu)
      for (int iv = 0; iv < G; ++iv) {
        const Eigen::Vector3d centre = faceDirection(face, cellCentre(iu), cellCentre(iv));
        const double* limits = &bounds.cos_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
        const double* planes = &bounds.plane_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
        const std::vector<int>& candidates =
            candidates_of[(face * blocks + iu / kBlock) * blocks + iv / kBlock];
        const int cell = face * G * G + iu * G + iv;
        for (auto& list : band_lists) list.clear();
        const double loosest = *std::min_element(limits, limits + bands);
        for (const int q : candidates) {
          const Eigen::Vector3d c_P = frames_[q].R_WP.transpose() * centre;  // x: dot with axis
          if (!(c_P.x() >= loosest)) continue;  // outside every band's cone
          const double vertical = (ty * c_P.x() - std::abs(c_P.z())) * regions.inv_ny;
          for (int b = 0; b < bands; ++b) {
            if (!(c_P.x() >= limits[b])) continue;
            if (regions.need_frustum &&
                !(std::min((regions.tx[b] * c_P.x() - std::abs(c_P.y())) * regions.inv_nx[b],
                           vertical) >= planes[b]))
              continue;
            band_lists[b].push_back(q);
          }
        }
        for (int b = 0; b < bands; ++b) {
          items_.insert(items_.end(), band_lists[b].begin(), band_lists[b].end());
          start_[static_cast<std::size_t>(cell) * bands + b + 1] = static_cast<int>(items_.size());
        }
      }
}

}  // namespace asr::nbv

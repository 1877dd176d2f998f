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
  validate(p);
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
  camera_offset_ = dz_max_ + 0.5 * params_.stereo_baseline;
  reach_ = camera_offset_ + fr.fcp * std::sqrt(1 + tan_half_fovx_ * tan_half_fovx_ +
                                               tan_half_fovy_ * tan_half_fovy_);
  d0_ = std::max(fr.ncp - camera_offset_, 1e-9);
  counts_needed_ = params_.aggregation == Aggregation::MeanTimesInverseCost;
  for (double d = d0_; d <= reach_; d *= kBandGrowth) band_lo_.push_back(d);
  // The pivots of all orientations lie within dz_max of the reference height, so each pivot's
  // ray to a pose at distance >= band_lo is within asin(dz_max / band_lo) of the reference
  // point's ray: a pose whose every line is further than threshold + that angle from the
  // reference ray has un = 0 in every orientation of the position.
  lines_prefilter_ = params_.line_reference == LineReference::Ray &&
                     params_.use_orientation_utility;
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
         a.stereo_baseline == p.stereo_baseline && a.stereo_mode == p.stereo_mode &&
         a.ptu.pan_min == p.ptu.pan_min && a.ptu.pan_max == p.ptu.pan_max &&
         a.ptu.tilt_min == p.ptu.tilt_min && a.ptu.tilt_max == p.ptu.tilt_max &&
         a.mount.ptu_position_R == p.mount.ptu_position_R &&
         a.mount.pivot_offset_T == p.mount.pivot_offset_T &&
         a.sphere_samples == p.sphere_samples &&
         a.normal_angle_threshold == p.normal_angle_threshold &&
         a.line_reference == p.line_reference && a.use_side_utility == p.use_side_utility &&
         a.use_orientation_utility == p.use_orientation_utility &&
         a.aggregation == p.aggregation;
}

void ViewIndex::buildLists() {
  const auto& fr = params_.frustum;
  const double tx = tan_half_fovx_, ty = tan_half_fovy_;
  const double half_baseline = 0.5 * params_.stereo_baseline;
  // Cube map lists, one per (direction cell, distance band). Counting the poses of a view (the
  // paper's mean) needs the whole frustum; otherwise only the ua cone can hold utility. Both
  // regions have their apex at the pivot, up to dz_max_ from the reference point, except that a
  // single camera's frustum (stereo modes either, left, right) has its apex b/2 to the side. In
  // mode both a pose within both cameras' frustums has |y| <= x tan(fovx / 2) - b/2 in the pivot
  // frame, and in band b its x is at most X_b = min(fcp, band top + dz_max_), so it lies in the
  // pivot's pyramid of horizontal half-width tan t_b = tan(fovx / 2) - b / (2 X_b): much narrower
  // than the single camera's near the robot, where most of the pairs are.
  const bool need_frustum = counts_needed_ || !params_.use_side_utility;
  const bool narrowed = need_frustum && params_.stereo_mode == StereoMode::Both;
  const double offset = need_frustum && !narrowed ? camera_offset_ : dz_max_;
  const int G = kCubeCells;
  const int bands = static_cast<int>(band_lo_.size());
  const int orientation_count = static_cast<int>(orientations_.size());
  // Per band: the pyramid's horizontal half-width tangent (< 0: nothing of the band is seen),
  // its circumscribed cone's half-angle and the angular margin of the pivot heights.
  std::vector<double> band_tx(bands, tx), band_cone(bands), margin(bands);
  for (int b = 0; b < bands; ++b) {
    const double top = b + 1 < bands ? band_lo_[b + 1] : reach_;
    if (narrowed) band_tx[b] = tx - half_baseline / std::min(fr.fcp, top + dz_max_);
    band_cone[b] = need_frustum ? std::atan(std::sqrt(std::max(band_tx[b], 0.0) * band_tx[b] + ty * ty))
                                : 0.5 * std::min(fr.fovx, fr.fovy);
    margin[b] = offset < band_lo_[b] ? std::asin(offset / band_lo_[b]) : kPi;
  }
  // The side planes' inward normals in the pivot frame (x forward, y left, z up): y <= x t has
  // the unit normal (t, -1, 0) / sqrt(1 + t^2), and so on; a direction p's signed distances to
  // the four planes are at least (t |p_x| - |p_y|) / sqrt(1 + t^2) and (ty p_x - |p_z|) / ...
  std::vector<double> band_inv_nx(bands);
  for (int b = 0; b < bands; ++b) band_inv_nx[b] = 1 / std::sqrt(1 + band_tx[b] * band_tx[b]);
  const double inv_ny = 1 / std::sqrt(1 + ty * ty);
  // A cell's angular radius, and so its limits, depend on (iu, iv) only: the six faces are
  // images of one another under axis permutations and sign flips.
  std::vector<double> cos_limit(static_cast<std::size_t>(G) * G * bands),
      plane_limit(static_cast<std::size_t>(G) * G * bands);
  const auto cellCentre = [G](int i) { return 0.5 * ((-1 + 2.0 * i / G) + (-1 + 2.0 * (i + 1) / G)); };
  double widest_angle = 0;  // the largest angle bound of any cell and band
  for (int iu = 0; iu < G; ++iu)
    for (int iv = 0; iv < G; ++iv) {
      const double radius = facePatch(-1 + 2.0 * iu / G, -1 + 2.0 * (iu + 1) / G,
                                      -1 + 2.0 * iv / G, -1 + 2.0 * (iv + 1) / G)
                                .radius;
      // Compared with one dot product per (cell, orientation); the extra 1e-7 rad keeps the
      // lists a superset of the exact bound (and covers the rounding of the symmetry).
      double* limits = &cos_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
      double* planes = &plane_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
      for (int b = 0; b < bands; ++b) {
        const double slack = margin[b] + radius + 1e-7;
        const double limit = band_cone[b] + slack;
        limits[b] = band_tx[b] < 0 ? 2.0 : (limit >= kPi ? -2.0 : std::cos(limit));
        if (band_tx[b] >= 0) widest_angle = std::max(widest_angle, limit);
        // The frustum is a rectangular pyramid, narrower than its circumscribed cone: a
        // direction within angle a of it lies within a of each of its four side half-spaces,
        // so its dot product with each inward unit normal is at least -sin(a).
        planes[b] = slack >= 0.5 * kPi ? -2.0 : -std::sin(slack);
      }
    }
  std::vector<double> ax(orientation_count), ay(orientation_count), az(orientation_count);
  for (int q = 0; q < orientation_count; ++q) {
    ax[q] = orientations_[q].axis.x();
    ay[q] = orientations_[q].axis.y();
    az[q] = orientations_[q].axis.z();
  }
  // Candidates per block of kBlock x kBlock cells: the orientations within the widest angle of
  // some cell of the block, by one dot product with the block's centre (every cell centre lies
  // within the block's radius of it), so a cell tests a few dozen orientations instead of all.
  constexpr int kBlock = 4;
  const int blocks = G / kBlock;
  std::vector<std::vector<int>> block_candidates(static_cast<std::size_t>(6) * blocks * blocks);
  for (int bu = 0; bu < blocks; ++bu)
    for (int bv = 0; bv < blocks; ++bv) {
      const double u0 = -1 + 2.0 * bu * kBlock / G, u1 = -1 + 2.0 * (bu + 1) * kBlock / G;
      const double v0 = -1 + 2.0 * bv * kBlock / G, v1 = -1 + 2.0 * (bv + 1) * kBlock / G;
      const double limit = widest_angle + facePatch(u0, u1, v0, v1).radius + 1e-7;
      const double cos_block = limit >= kPi ? -2.0 : std::cos(limit);
      for (int face = 0; face < 6; ++face) {
        const Eigen::Vector3d centre = faceDirection(face, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
        std::vector<int>& candidates = block_candidates[(face * blocks + bu) * blocks + bv];
        for (int q = 0; q < orientation_count; ++q)
          if (ax[q] * centre.x() + ay[q] * centre.y() + az[q] * centre.z() >= cos_block)
            candidates.push_back(q);
      }
    }
  start_.assign(static_cast<std::size_t>(6 * G * G) * bands + 1, 0);
  items_.clear();
  std::vector<std::vector<int>> band_lists(bands);
  items_.reserve(static_cast<std::size_t>(6 * G * G) * bands * 8);
  for (int face = 0; face < 6; ++face)
    for (int iu = 0; iu < G; ++iu)
      for (int iv = 0; iv < G; ++iv) {
        const Eigen::Vector3d centre = faceDirection(face, cellCentre(iu), cellCentre(iv));
        const double* limits = &cos_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
        const double* planes = &plane_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
        const std::vector<int>& candidates =
            block_candidates[(face * blocks + iu / kBlock) * blocks + iv / kBlock];
        const int cell = face * G * G + iu * G + iv;
        for (auto& list : band_lists) list.clear();
        const double loosest = *std::min_element(limits, limits + bands);
        for (const int q : candidates) {
          const Eigen::Vector3d c_P = frames_[q].R_WP.transpose() * centre;  // x: dot with axis
          if (!(c_P.x() >= loosest)) continue;  // outside every band's cone
          const double vertical = (ty * c_P.x() - std::abs(c_P.z())) * inv_ny;
          for (int b = 0; b < bands; ++b) {
            if (!(c_P.x() >= limits[b])) continue;
            if (need_frustum &&
                !(std::min((band_tx[b] * c_P.x() - std::abs(c_P.y())) * band_inv_nx[b], vertical) >=
                  planes[b]))
              continue;
            band_lists[b].push_back(q);
          }
        }
        for (int b = 0; b < bands; ++b) {
          items_.insert(items_.end(), band_lists[b].begin(), band_lists[b].end());
          start_[static_cast<std::size_t>(cell) * bands + b + 1] =
              static_cast<int>(items_.size());
        }
      }

}

}  // namespace asr::nbv

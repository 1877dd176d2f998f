#include "core/nbv/position_rater.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/camera_convention.h"
#include "core/nbv/raised_cosine.h"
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

void PositionRating::clear() {
  orientations.clear();
  offsets.clear();
  scores.clear();
}

PositionRater::PositionRater(const PredictedPoses& poses, const std::vector<int>& target_types,
                             std::vector<OrientationSample> orientations,
                             const NbvParameters& params)
    : params_(validated(params)),
      orientations_(std::move(orientations)),
      side_shape_(0.5 * std::min(params_.frustum.fovx, params_.frustum.fovy)),
      normal_shape_(params_.normal_angle_threshold),
      depth_shape_(0.5 * std::abs(params_.frustum.fcp - params_.frustum.ncp)) {
  if (orientations_.empty())
    throw std::invalid_argument("no camera orientation is reachable within the PTU's tilt limits");
  type_count_ = static_cast<int>(poses.types().size());
  std::vector<std::uint8_t> is_target(type_count_, target_types.empty() ? 1 : 0);
  for (int t : target_types) {
    if (t < 0 || t >= type_count_)
      throw std::invalid_argument("unknown target type index " + std::to_string(t));
    is_target[t] = 1;
  }
  runtime_.assign(type_count_, 0.0);
  std::vector<std::uint8_t> has_pose(type_count_, 0);
  for (int t = 0; t < type_count_; ++t) runtime_[t] = poses.types()[t].detection_runtime_s;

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
  double dz_max = 0;
  for (auto& f : frames_) {
    f.dz = f.z - z_ref_;
    dz_max = std::max(dz_max, std::abs(f.dz));
  }
  const auto& fr = params_.frustum;
  const double tx = std::tan(0.5 * fr.fovx), ty = std::tan(0.5 * fr.fovy);
  const double m = dz_max + 0.5 * params_.stereo_baseline;  // camera centres from the reference
  reach_ = m + fr.fcp * std::sqrt(1 + tx * tx + ty * ty);
  d0_ = std::max(fr.ncp - m, 1e-9);
  for (double d = d0_; d <= reach_; d *= kBandGrowth) band_lo_.push_back(d);
  // The pivots of all orientations lie within dz_max of the reference height, so each pivot's
  // ray to a pose at distance >= band_lo is within asin(dz_max / band_lo) of the reference
  // point's ray: a pose whose every line is further than threshold + that angle from the
  // reference ray has un = 0 in every orientation of the position.
  lines_prefilter_ = params_.line_reference == LineReference::Ray &&
                     params_.use_orientation_utility;
  for (double lo : band_lo_) {
    const double slack = dz_max < lo ? std::asin(dz_max / lo) : kPi;
    const double limit = params_.normal_angle_threshold + slack + 1e-9;
    line_skip_cos_.push_back(limit >= kPi ? -2.0 : std::cos(limit));
  }

  // Searchable poses, gathered in pose order, then stored cell by cell of the uniform grid (in
  // pose order within a cell): rate() walks the cells' poses in the same order as before, so the
  // sums are the same bit for bit, but reads them contiguously.
  struct Searchable {
    Eigen::Vector3d x;
    int type, line_begin, line_end;
  };
  std::vector<Searchable> found;
  std::vector<Eigen::Vector3d> found_lines;
  for (const auto& p : poses.poses()) {
    if (!is_target[p.type]) continue;
    const bool seen_anywhere = p.lines_W.empty();
    if (!seen_anywhere && p.activeCount() == 0) continue;
    Searchable f{p.X_WO.translation(), p.type, static_cast<int>(found_lines.size()), 0};
    for (std::size_t k = 0; k < p.lines_W.size(); ++k)
      if (p.active[k]) found_lines.push_back(p.lines_W[k]);
    f.line_end = static_cast<int>(found_lines.size());
    found.push_back(f);
    has_pose[p.type] = 1;
  }
  for (int t = 0; t < type_count_; ++t)
    if (is_target[t] && has_pose[t]) total_runtime_ += runtime_[t];

  // Uniform grid (cell = reach), CSR over the stored order.
  if (!found.empty()) {
    double lo_x = found[0].x.x(), lo_y = found[0].x.y(), hi_x = lo_x, hi_y = lo_y;
    for (const auto& f : found) {
      lo_x = std::min(lo_x, f.x.x());
      lo_y = std::min(lo_y, f.x.y());
      hi_x = std::max(hi_x, f.x.x());
      hi_y = std::max(hi_y, f.x.y());
    }
    grid_lo_ = Eigen::Vector2d(lo_x, lo_y);
    grid_w_ = static_cast<int>((hi_x - lo_x) / reach_) + 1;
    grid_h_ = static_cast<int>((hi_y - lo_y) / reach_) + 1;
    std::vector<int> cell(found.size());
    cell_start_.assign(static_cast<std::size_t>(grid_w_) * grid_h_ + 1, 0);
    for (std::size_t i = 0; i < found.size(); ++i) {
      const int cx = std::min(grid_w_ - 1, static_cast<int>((found[i].x.x() - lo_x) / reach_));
      const int cy = std::min(grid_h_ - 1, static_cast<int>((found[i].x.y() - lo_y) / reach_));
      cell[i] = cy * grid_w_ + cx;
      ++cell_start_[cell[i] + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    std::vector<int> order(found.size());
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < found.size(); ++i) order[fill[cell[i]]++] = static_cast<int>(i);
    const std::size_t n = found.size();
    px_.resize(n);
    py_.resize(n);
    pz_.resize(n);
    ptype_.resize(n);
    line_begin_.resize(n);
    line_end_.resize(n);
    lines_.reserve(found_lines.size());
    for (std::size_t k = 0; k < n; ++k) {
      const Searchable& f = found[order[k]];
      px_[k] = f.x.x();
      py_[k] = f.x.y();
      pz_[k] = f.x.z();
      ptype_[k] = f.type;
      line_begin_[k] = static_cast<int>(lines_.size());
      lines_.insert(lines_.end(), found_lines.begin() + f.line_begin, found_lines.begin() + f.line_end);
      line_end_[k] = static_cast<int>(lines_.size());
    }
  }

  // Cube map lists. Counting the poses of a view (the paper's mean) needs the whole frustum;
  // otherwise only the ua cone can hold utility. Both regions have their apex at the pivot, up to
  // dz_max from the reference point, except that a single camera's frustum (stereo modes either,
  // left, right) has its apex b/2 to the side: in mode both a pose within both cameras'
  // frustums has |y| <= x tan(fovx / 2) - b/2, so it lies in the pivot's frustum.
  counts_needed_ = params_.aggregation == Aggregation::MeanTimesInverseCost;
  const bool need_frustum = counts_needed_ || !params_.use_side_utility;
  const double cone = need_frustum ? std::atan(std::sqrt(tx * tx + ty * ty))
                                   : 0.5 * std::min(fr.fovx, fr.fovy);
  const double offset = need_frustum && params_.stereo_mode != StereoMode::Both ? m : dz_max;
  const int G = kCubeCells;
  const int bands = static_cast<int>(band_lo_.size());
  const int orientation_count = static_cast<int>(orientations_.size());
  list_start_.assign(static_cast<std::size_t>(6 * G * G) + 1, 0);
  list_count_.assign(static_cast<std::size_t>(6 * G * G) * bands, 0);
  // The angle bound only shrinks from band to band (asin(offset / distance) falls), so each
  // cell's lists are prefixes of one list, ordered by the last band an orientation is in.
  // (The order inside a list does not matter: each orientation sums into its own slots.)
  // A cell's angular radius, and so its band limits, depend on (iu, iv) only: the six faces are
  // images of one another under axis permutations and sign flips.
  std::vector<double> margin(bands), cos_limit(static_cast<std::size_t>(G) * G * bands),
      plane_limit(static_cast<std::size_t>(G) * G * bands),
      ax(orientation_count), ay(orientation_count), az(orientation_count), dot(orientation_count);
  std::vector<int> in_cell, in_cell_band, per_band(bands + 1), fill(bands + 1);
  in_cell.reserve(orientation_count);
  in_cell_band.reserve(orientation_count);
  const auto cellCentre = [G](int i) { return 0.5 * ((-1 + 2.0 * i / G) + (-1 + 2.0 * (i + 1) / G)); };
  for (int b = 0; b < bands; ++b)
    margin[b] = offset < band_lo_[b] ? std::asin(offset / band_lo_[b]) : kPi;
  double widest_angle = 0;  // the largest angle bound of any cell and band
  for (int iu = 0; iu < G; ++iu)
    for (int iv = 0; iv < G; ++iv) {
      const double radius = facePatch(-1 + 2.0 * iu / G, -1 + 2.0 * (iu + 1) / G,
                                      -1 + 2.0 * iv / G, -1 + 2.0 * (iv + 1) / G)
                                .radius;
      // Compared with one dot product per (cell, orientation); the extra 1e-7 rad keeps the
      // lists a superset of the exact bound (and covers the rounding of the symmetry). The
      // cosines are made non-decreasing from band to band (a no-op in exact arithmetic, and it
      // only widens lists), so an orientation's last band is where its scan stops.
      double* limits = &cos_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
      for (int b = 0; b < bands; ++b) {
        const double limit = cone + margin[b] + radius + 1e-7;
        limits[b] = limit >= kPi ? -2.0 : std::cos(limit);
        widest_angle = std::max(widest_angle, limit);
      }
      for (int b = bands - 2; b >= 0; --b) limits[b] = std::min(limits[b], limits[b + 1]);
      // The frustum is a rectangular pyramid, narrower than its circumscribed cone: a direction
      // within angle a of it lies within a of each of its four side half-spaces, so its dot
      // product with each inward unit normal is at least -sin(a).
      double* planes = &plane_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
      for (int b = 0; b < bands; ++b) {
        const double slack = margin[b] + radius + 1e-7;
        planes[b] = slack >= 0.5 * kPi ? -2.0 : -std::sin(slack);
      }
      for (int b = bands - 2; b >= 0; --b) planes[b] = std::min(planes[b], planes[b + 1]);
    }
  // The side planes' inward unit normals per orientation, in the world (pivot frame: x forward,
  // y left, z up; y <= x tan(fovx / 2) has the normal (tan(fovx / 2), -1, 0) / |.|, and so on).
  std::vector<Eigen::Matrix<double, 3, 4>> normals(orientation_count);
  {
    const double nx = std::sqrt(1 + tx * tx), ny = std::sqrt(1 + ty * ty);
    Eigen::Matrix<double, 3, 4> n_P;
    n_P.col(0) = Eigen::Vector3d(tx, -1, 0) / nx;
    n_P.col(1) = Eigen::Vector3d(tx, 1, 0) / nx;
    n_P.col(2) = Eigen::Vector3d(ty, 0, -1) / ny;
    n_P.col(3) = Eigen::Vector3d(ty, 0, 1) / ny;
    for (int q = 0; q < orientation_count; ++q) normals[q] = frames_[q].R_WP * n_P;
  }
  for (int q = 0; q < orientation_count; ++q) {
    ax[q] = orientations_[q].axis.x();
    ay[q] = orientations_[q].axis.y();
    az[q] = orientations_[q].axis.z();
  }
  // Candidates per block of kBlock x kBlock cells: the orientations within band 0's widest angle
  // of some cell of the block, by one dot product with the block's centre (every cell centre lies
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
  list_items_.reserve(static_cast<std::size_t>(6 * G * G) * 16);
  for (int face = 0; face < 6; ++face)
    for (int iu = 0; iu < G; ++iu)
      for (int iv = 0; iv < G; ++iv) {
        const Eigen::Vector3d centre = faceDirection(face, cellCentre(iu), cellCentre(iv));
        const double* limits = &cos_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
        const double* planes = &plane_limit[(static_cast<std::size_t>(iu) * G + iv) * bands];
        const std::vector<int>& candidates =
            block_candidates[(face * blocks + iu / kBlock) * blocks + iv / kBlock];
        in_cell.clear();
        in_cell_band.clear();
        std::fill(per_band.begin(), per_band.end(), 0);
        const double widest = limits[0];
        for (const int q : candidates) {
          dot[q] = ax[q] * centre.x() + ay[q] * centre.y() + az[q] * centre.z();
          if (!(dot[q] >= widest)) continue;
          int last = 0;
          while (last + 1 < bands && dot[q] >= limits[last + 1]) ++last;
          if (need_frustum) {
            const double nearest = (normals[q].transpose() * centre).minCoeff();
            while (last >= 0 && !(nearest >= planes[last])) --last;
            if (last < 0) continue;
          }
          in_cell.push_back(q);
          in_cell_band.push_back(last);
          ++per_band[last + 1];
        }
        const int cell = face * G * G + iu * G + iv;
        // Counting sort by last band, descending: band b's list is the first
        // (orientations with last band >= b) items.
        int in_lists = 0;
        for (int b = bands; b >= 1; --b) {
          in_lists += per_band[b];
          list_count_[static_cast<std::size_t>(cell) * bands + (b - 1)] = in_lists;
        }
        const std::size_t base = list_items_.size();
        list_items_.resize(base + in_lists);
        for (int b = bands, at = 0; b >= 1; --b) {
          fill[b] = at;
          at += per_band[b];
        }
        for (std::size_t k = 0; k < in_cell.size(); ++k)
          list_items_[base + fill[in_cell_band[k] + 1]++] = in_cell[k];
        list_start_[cell + 1] = static_cast<int>(list_items_.size());
      }

  scratch_ = Scratch(*this);
}

// Inline (and defined before rate()): in a shared-library build an out-of-line member could be
// interposed, so the compiler would keep the call in rate()'s per-pose loop.
inline int PositionRater::cellOfDirection(const Eigen::Vector3d& d) const {
  const Eigen::Vector3d a = d.cwiseAbs();
  const int axis = a.x() >= a.y() ? (a.x() >= a.z() ? 0 : 2) : (a.y() >= a.z() ? 1 : 2);
  const int face = axis * 2 + (d[axis] < 0 ? 1 : 0);
  const double inv = 1.0 / a[axis];
  const int G = kCubeCells;
  const int iu = std::clamp(static_cast<int>((d[(axis + 1) % 3] * inv + 1) * 0.5 * G), 0, G - 1);
  const int iv = std::clamp(static_cast<int>((d[(axis + 2) % 3] * inv + 1) * 0.5 * G), 0, G - 1);
  return face * G * G + iu * G + iv;
}

inline int PositionRater::bandOf(double dist) const {
  int b = 0;
  while (b + 1 < static_cast<int>(band_lo_.size()) && dist >= band_lo_[b + 1]) ++b;
  return b;
}

PositionRater::Scratch::Scratch(const PositionRater& rater) {
  const std::size_t slots = rater.orientations_.size() * rater.type_count_;
  acc_u.assign(slots, 0.0);
  acc_n.assign(slots, 0);
  touched_flag.assign(rater.orientations_.size(), 0);
}

bool PositionRater::rate(const Eigen::Vector2d& xy, PositionRating& out) {
  return rate(xy, scratch_, out);
}

bool PositionRater::rate(const Eigen::Vector2d& xy, Scratch& scratch, PositionRating& out) const {
  out.clear();
  if (px_.empty()) return false;
  const auto& fr = params_.frustum;
  const double tx = std::tan(0.5 * fr.fovx), ty = std::tan(0.5 * fr.fovy);
  const double half_b = 0.5 * params_.stereo_baseline;
  const double mid = 0.5 * (fr.fcp + fr.ncp);
  const double side_max = side_shape_.max();
  const double cos_side = std::cos(side_max);
  // x^2 below this times |e|^2: surely c <= cos_side (for a side angle under 90 degrees).
  const double cos_side_sq_low = cos_side > 0 ? cos_side * cos_side * (1 - 1e-9) : -1.0;
  // Below this cosine the best line's angle is surely >= the threshold, so un = 0.
  const double cos_normal_zero = std::cos(std::min(kPi, params_.normal_angle_threshold + 1e-9));
  const int bands = static_cast<int>(band_lo_.size());
  const double reach2 = reach_ * reach_;
  const bool stereo_both = params_.stereo_mode == StereoMode::Both;
  const bool stereo_either = params_.stereo_mode == StereoMode::Either;
  const bool stereo_left = params_.stereo_mode == StereoMode::Left;
  const int cx = static_cast<int>(std::floor((xy.x() - grid_lo_.x()) / reach_));
  const int cy = static_cast<int>(std::floor((xy.y() - grid_lo_.y()) / reach_));
  bool any = false;

  for (int gy = std::max(0, cy - 1); gy <= std::min(grid_h_ - 1, cy + 1); ++gy)
    for (int gx = std::max(0, cx - 1); gx <= std::min(grid_w_ - 1, cx + 1); ++gx) {
      const int xy_cell = gy * grid_w_ + gx;
      for (int i = cell_start_[xy_cell]; i < cell_start_[xy_cell + 1]; ++i) {
        const Eigen::Vector3d d(px_[i] - xy.x(), py_[i] - xy.y(), pz_[i] - z_ref_);
        const double dist2 = d.squaredNorm();
        if (dist2 > reach2) continue;
        any = true;
        const double dist = std::sqrt(dist2);
        if (dist < d0_) continue;  // closer than any frustum's near plane
        const Eigen::Vector3d dir = d / dist;
        const int band = bandOf(dist);
        const int lines_begin = line_begin_[i], lines_end = line_end_[i];
        // un = 0 in every orientation (see lines_prefilter_) unless some active line comes
        // within the band's limit: the pose adds no utility here and is skipped, unless the
        // mean needs its count. The first line within the limit decides.
        bool unseen = false;
        if (lines_prefilter_ && lines_begin != lines_end) {
          const double limit = line_skip_cos_[band];
          unseen = true;
          for (int l = lines_begin; l < lines_end; ++l)
            if (-lines_[l].dot(dir) >= limit) {
              unseen = false;
              break;
            }
          if (unseen && !counts_needed_) continue;
        }
        const bool use_lines = lines_begin != lines_end && params_.use_orientation_utility;
        const int cell = cellOfDirection(dir);
        const int t = ptype_[i];
        const int list_begin = list_start_[cell];
        const int list_end =
            list_begin + list_count_[static_cast<std::size_t>(cell) * bands + band];
        for (int li = list_begin; li < list_end; ++li) {
          const int q = list_items_[li];
          const Frame& f = frames_[q];
          const Eigen::Vector3d e(d.x(), d.y(), d.z() - f.dz);  // pivot -> pose
          // The pose in the pivot frame (R_WP^T e). All tests are evaluated and combined
          // without branching: which orientations of a list hold the pose is unpredictable, and
          // one mispredicted branch costs more than the dot products it would save.
          const double x = f.R_WP.col(0).dot(e);
          const double y = f.R_WP.col(1).dot(e);
          const double z = f.R_WP.col(2).dot(e);
          const double half_width = x * tx;
          const bool in_left = std::abs(y - half_b) <= half_width;
          const bool in_right = std::abs(y + half_b) <= half_width;
          const bool in_stereo = stereo_both   ? in_left & in_right
                                 : stereo_either ? in_left | in_right
                                 : stereo_left   ? in_left
                                                 : in_right;
          const bool in = (x >= fr.ncp) & (x <= fr.fcp) & (std::abs(z) <= x * ty) & in_stereo;
          if (!in) continue;
          const std::size_t slot = static_cast<std::size_t>(q) * type_count_ + t;
          if (!scratch.touched_flag[q]) {
            scratch.touched_flag[q] = 1;
            scratch.touched.push_back(q);
          }
          ++scratch.acc_n[slot];
          if (unseen) continue;
          // Cheap tests first: a factor that is certainly 0 skips the sqrt, division and
          // acos/cos calls (adding 0 would not change the sum). x > 0 here, so ua = 0 when
          // x^2 <= cos^2(side_max) |e|^2; the factor below 1 keeps that test on the safe side
          // of rounding, and the exact test on c = x / |e| follows.
          const double norm2 = e.squaredNorm();
          if (params_.use_side_utility && x * x <= cos_side_sq_low * norm2) continue;
          const double norm = std::sqrt(norm2);  // e.norm()
          const double c = x / norm;
          if (params_.use_side_utility && !(c > cos_side)) continue;
          double best = 1.0;
          if (use_lines) {
            const Eigen::Vector3d ref = params_.line_reference == LineReference::Ray
                                            ? Eigen::Vector3d(-e / norm)
                                            : Eigen::Vector3d(-f.R_WP.col(0));
            // The best line's cosine; two independent maxima (the max does not depend on
            // the order) halve the loop's dependency chain.
            double best0 = -2.0, best1 = -2.0;
            int l = lines_begin;
            for (; l + 1 < lines_end; l += 2) {
              best0 = std::max(best0, lines_[l].dot(ref));
              best1 = std::max(best1, lines_[l + 1].dot(ref));
            }
            if (l < lines_end) best0 = std::max(best0, lines_[l].dot(ref));
            best = std::max(best0, best1);
            if (best < cos_normal_zero) continue;
          }
          double u = params_.use_side_utility ? side_shape_(c) : 1.0;
          if (params_.use_proximity_utility) u *= depth_shape_(std::abs(x - mid));
          if (use_lines) u *= normal_shape_(best);
          scratch.acc_u[slot] += u;
        }
      }
    }

  std::sort(scratch.touched.begin(), scratch.touched.end());
  for (int q : scratch.touched) {
    const std::size_t base = static_cast<std::size_t>(q) * type_count_;
    const int begin = static_cast<int>(out.scores.size());
    for (int t = 0; t < type_count_; ++t) {
      if (scratch.acc_u[base + t] > 0)
        out.scores.push_back(TypeScore{t, scratch.acc_u[base + t], scratch.acc_n[base + t], runtime_[t]});
      scratch.acc_u[base + t] = 0;
      scratch.acc_n[base + t] = 0;
    }
    scratch.touched_flag[q] = 0;
    if (static_cast<int>(out.scores.size()) > begin) {
      out.orientations.push_back(q);
      out.offsets.push_back(begin);
    }
  }
  scratch.touched.clear();
  if (!out.orientations.empty()) out.offsets.push_back(static_cast<int>(out.scores.size()));
  return any;
}

}  // namespace asr::nbv

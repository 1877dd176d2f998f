#include "core/nbv/position_rater.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace asr::nbv {

void PositionRating::clear() {
  orientations.clear();
  offsets.clear();
  scores.clear();
}

PositionRater::PositionRater(const PredictedPoses& poses, const std::vector<int>& target_types,
                             const ViewIndex& index, const NbvParameters& params,
                             const std::vector<OrientedBox>& occluders)
    : index_(&index), params_(params) {
  requireValid(params_);
  if (!index.compatibleWith(params_))
    throw std::invalid_argument("the view index was built for other sensor or utility parameters");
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
  const double reach = index.reach();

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
    Searchable f{p.X_WB.translation(), p.type, static_cast<int>(found_lines.size()), 0};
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
    grid_w_ = static_cast<int>((hi_x - lo_x) / reach) + 1;
    grid_h_ = static_cast<int>((hi_y - lo_y) / reach) + 1;
    std::vector<int> cell(found.size());
    cell_start_.assign(static_cast<std::size_t>(grid_w_) * grid_h_ + 1, 0);
    for (std::size_t i = 0; i < found.size(); ++i) {
      const int cx = std::min(grid_w_ - 1, static_cast<int>((found[i].x.x() - lo_x) / reach));
      const int cy = std::min(grid_h_ - 1, static_cast<int>((found[i].x.y() - lo_y) / reach));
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
    lines_x_.reserve(found_lines.size() + n);
    lines_y_.reserve(found_lines.size() + n);
    lines_z_.reserve(found_lines.size() + n);
    for (std::size_t k = 0; k < n; ++k) {
      const Searchable& f = found[order[k]];
      px_[k] = f.x.x();
      py_[k] = f.x.y();
      pz_[k] = f.x.z();
      ptype_[k] = f.type;
      line_begin_[k] = static_cast<int>(lines_x_.size());
      for (int l = f.line_begin; l < f.line_end; ++l) {
        lines_x_.push_back(found_lines[l].x());
        lines_y_.push_back(found_lines[l].y());
        lines_z_.push_back(found_lines[l].z());
      }
      // An even count, for two lines at a time: the last line again (the best is the same).
      if ((f.line_end - f.line_begin) % 2 == 1) {
        lines_x_.push_back(lines_x_.back());
        lines_y_.push_back(lines_y_.back());
        lines_z_.push_back(lines_z_.back());
      }
      line_end_[k] = static_cast<int>(lines_x_.size());
    }
    if (!occluders.empty()) {
      occluder_boxes_ = std::make_shared<const std::vector<OrientedBox>>(occluders);
      occluders_.reserve(n);
      for (std::size_t k = 0; k < n; ++k)
        occluders_.emplace_back(*occluder_boxes_, Eigen::Vector3d(px_[k], py_[k], pz_[k]), reach);
    }
  }

  scratch_ = Scratch(*this);
}

PositionRater::Scratch::Scratch(const PositionRater& rater) {
  const std::size_t orientations = rater.index_->orientations().size();
  const std::size_t slots = orientations * rater.type_count_;
  acc_u.assign(slots, 0.0);
  acc_n.assign(slots, 0);
  touched_flag.assign(orientations, 0);
  touched.assign(orientations, 0);
  inside_q.assign(orientations, 0);
  inside_x.assign(orientations, 0.0);
  inside_norm2.assign(orientations, 0.0);
}

bool PositionRater::rate(const Eigen::Vector2d& xy, PositionRating& out) {
  return rate(xy, scratch_, out);
}

bool PositionRater::rate(const Eigen::Vector2d& xy, Scratch& scratch, PositionRating& out) const {
  out.clear();
  if (px_.empty()) return false;
  const ViewIndex& index = *index_;
  const auto& fr = params_.frustum;
  const double tx = index.tanHalfFovX(), ty = index.tanHalfFovY();
  const double half_b = 0.5 * params_.mount.stereo_baseline;
  const double mid = 0.5 * (fr.fcp + fr.ncp);
  const double side_max = index.sideShape().max();
  const double cos_side = std::cos(side_max);
  // x^2 below this times |e|^2: surely c <= cos_side (for a side angle under 90 degrees).
  const double cos_side_sq_low = cos_side > 0 ? cos_side * cos_side * (1 - 1e-9) : -1.0;
  // Below this cosine the best line's angle is surely >= the threshold, so un = 0.
  const double cos_normal_zero = std::cos(std::min(kPi, params_.normal_angle_threshold + 1e-9));
  const double reach = index.reach(), reach2 = reach * reach;
  const double z_ref = index.referenceHeight(), nearest = index.nearest();
  const bool stereo_both = params_.stereo_mode == StereoMode::Both;
  const bool stereo_either = params_.stereo_mode == StereoMode::Either;
  const bool stereo_left = params_.stereo_mode == StereoMode::Left;
  const int cx = static_cast<int>(std::floor((xy.x() - grid_lo_.x()) / reach));
  const int cy = static_cast<int>(std::floor((xy.y() - grid_lo_.y()) / reach));
  bool any = false;
  int touched = 0;  // orientations with a culled pose: scratch.touched[0 .. touched)

  for (int gy = std::max(0, cy - 1); gy <= std::min(grid_h_ - 1, cy + 1); ++gy)
    for (int gx = std::max(0, cx - 1); gx <= std::min(grid_w_ - 1, cx + 1); ++gx) {
      const int xy_cell = gy * grid_w_ + gx;
      for (int i = cell_start_[xy_cell]; i < cell_start_[xy_cell + 1]; ++i) {
        const Eigen::Vector3d d(px_[i] - xy.x(), py_[i] - xy.y(), pz_[i] - z_ref);
        const double dist2 = d.squaredNorm();
        if (dist2 > reach2) continue;
        any = true;
        const double dist = std::sqrt(dist2);
        if (dist < nearest) continue;  // closer than any frustum's near plane
        const Eigen::Vector3d dir = d / dist;
        const int band = index.bandOf(dist);
        const int lines_begin = line_begin_[i], lines_end = line_end_[i];
        // un = 0 in every orientation (see ViewIndex::linesPrefilter) unless some active line
        // comes within the band's limit (the first such line decides): otherwise the pose adds
        // no utility here. Without the mean's counts it is skipped at once; with them it is
        // counted, and the test waits until some frustum holds it (most poses are in none).
        const bool prefilter = index.linesPrefilter() && lines_begin != lines_end;
        const auto unseen = [&] {
          const double limit = index.lineSkipCosine(band);
          for (int l = lines_begin; l < lines_end; ++l)
            if (-((lines_x_[l] * dir.x() + lines_y_[l] * dir.y()) + lines_z_[l] * dir.z()) >= limit)
              return false;
          return true;
        };
        if (prefilter && !index.countsNeeded() && unseen()) continue;
        const bool use_lines = lines_begin != lines_end && params_.use_orientation_utility;
        const int cell = index.cellOf(dir);
        const int t = ptype_[i];
        // The orientations whose frustum holds the pose, found without branching (which ones
        // of a list do is unpredictable, and a mispredicted branch costs more than the dot
        // products it would save) and compacted into scratch.inside, then rated.
        const int* const list_end = index.listEnd(cell, band);
        int inside = 0;
        for (const int* item = index.listBegin(cell, band); item != list_end; ++item) {
          const int q = *item;
          const ViewIndex::Frame& f = index.frame(q);
          const Eigen::Vector3d e(d.x(), d.y(), d.z() - f.dz);  // pivot -> pose
          // The pose in the pivot frame (R_WP^T e).
          const double x = f.R_WP.col(0).dot(e);
          const double y = f.R_WP.col(1).dot(e);
          const double z = f.R_WP.col(2).dot(e);
          const double half_width = x * tx;
          const bool in_left = std::abs(y - half_b) <= half_width;
          const bool in_right = std::abs(y + half_b) <= half_width;
          const bool in_stereo = stereo_both     ? in_left & in_right
                                 : stereo_either ? in_left | in_right
                                 : stereo_left   ? in_left
                                                 : in_right;
          const bool in = (x >= fr.ncp) & (x <= fr.fcp) & (std::abs(z) <= x * ty) & in_stereo;
          scratch.inside_q[inside] = q;
          scratch.inside_x[inside] = x;
          inside += in;
        }
        // Count the pose in each of them, and keep (again without branching) those where ua can
        // be positive: x > 0 here, so ua = 0 when x^2 <= cos^2(side_max) |e|^2; the factor
        // below 1 keeps that test on the safe side of rounding, and the exact test on
        // c = x / |e| follows. A factor that is certainly 0 skips the rest (adding 0 would not
        // change the sum).
        int in_cone = 0;
        for (int k = 0; k < inside; ++k) {
          const int q = scratch.inside_q[k];
          const double x = scratch.inside_x[k];
          ++scratch.acc_n[static_cast<std::size_t>(q) * type_count_ + t];
          scratch.touched[touched] = q;
          touched += !scratch.touched_flag[q];
          scratch.touched_flag[q] = 1;
          const double dz = d.z() - index.frame(q).dz;
          const double norm2 = d.x() * d.x() + d.y() * d.y() + dz * dz;  // e.squaredNorm()
          scratch.inside_q[in_cone] = q;
          scratch.inside_x[in_cone] = x;
          scratch.inside_norm2[in_cone] = norm2;
          in_cone += !(params_.use_side_utility && x * x <= cos_side_sq_low * norm2);
        }
        if (in_cone == 0 || (prefilter && index.countsNeeded() && unseen())) continue;
        for (int k = 0; k < in_cone; ++k) {
          const int q = scratch.inside_q[k];
          const double x = scratch.inside_x[k];
          const double norm = std::sqrt(scratch.inside_norm2[k]);  // e.norm()
          const double c = x / norm;
          if (params_.use_side_utility && !(c > cos_side)) continue;
          const ViewIndex::Frame& f = index.frame(q);
          double best = 1.0;
          // Hidden behind a found object from this orientation's pivot: no utility.
          if (!occluders_.empty() && !occluders_[i].empty() &&
              occluders_[i].hides(Eigen::Vector3d(xy.x(), xy.y(), z_ref + f.dz)))
            continue;
          if (use_lines) {
            const Eigen::Vector3d e(d.x(), d.y(), d.z() - f.dz);  // pivot -> pose
            const Eigen::Vector3d ref = params_.line_reference == LineReference::Ray
                                            ? Eigen::Vector3d(-e / norm)
                                            : Eigen::Vector3d(-f.R_WP.col(0));
            // The best line's cosine, two lines at a time (the max does not depend on the
            // order; each lane is (x rx + y ry) + z rz, as Vector3d::dot rounds it).
            Eigen::Array2d best2 = Eigen::Array2d::Constant(-2.0);
            for (int l = lines_begin; l < lines_end; l += 2) {
              const Eigen::Map<const Eigen::Array2d> lx(&lines_x_[l]), ly(&lines_y_[l]),
                  lz(&lines_z_[l]);
              best2 = best2.max(lx * ref.x() + ly * ref.y() + lz * ref.z());
            }
            best = std::max(best2[0], best2[1]);
            if (best < cos_normal_zero) continue;
          }
          double u = params_.use_side_utility ? index.sideShape()(c) : 1.0;
          if (params_.use_proximity_utility) u *= index.depthShape()(std::abs(x - mid));
          if (use_lines) u *= index.normalShape()(best);
          scratch.acc_u[static_cast<std::size_t>(q) * type_count_ + t] += u;
        }
      }
    }

  std::sort(scratch.touched.begin(), scratch.touched.begin() + touched);
  for (int j = 0; j < touched; ++j) {
    const int q = scratch.touched[j];
    const std::size_t base = static_cast<std::size_t>(q) * type_count_;
    const int begin = static_cast<int>(out.scores.size());
    for (int t = 0; t < type_count_; ++t) {
      if (scratch.acc_u[base + t] > 0)
        out.scores.push_back(
            TypeScore{t, scratch.acc_u[base + t], scratch.acc_n[base + t], runtime_[t]});
      scratch.acc_u[base + t] = 0;
      scratch.acc_n[base + t] = 0;
    }
    scratch.touched_flag[q] = 0;
    if (static_cast<int>(out.scores.size()) > begin) {
      out.orientations.push_back(q);
      out.offsets.push_back(begin);
    }
  }
  if (!out.orientations.empty()) out.offsets.push_back(static_cast<int>(out.scores.size()));
  return any;
}

}  // namespace asr::nbv

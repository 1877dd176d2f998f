#pragma once
// Rates every candidate orientation at one robot position at once (paper Algo. 2 lines 4-9,
// the utility part): frustum culling and ua ud un per type. Built once per NBV estimation from
// the searchable poses; rating a position allocates nothing once its buffers have grown.
//
// Speed comes from three exact prefilters, none of which changes a rating:
// - a uniform xy grid over the poses finds those within reach of the position (the stereo
//   frustum's circumradius plus the camera offsets);
// - a cube map of directions lists, per direction cell and distance band, the orientations
//   whose frustum (or, when only utilities matter, whose ua cone) can contain a pose seen in
//   that direction, so each pose meets a handful of orientations instead of all of them;
// - a pose none of whose active lines of sight comes within reach of the threshold from the
//   position's rays (un = 0 in every orientation) adds no utility there and is skipped.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/nbv/candidate_sampling.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/object_set.h"
#include "core/nbv/predicted_poses.h"
#include "core/nbv/raised_cosine.h"

namespace asr::nbv {

// The per-orientation type scores of one position: orientation `orientations[i]` owns
// scores[offsets[i] .. offsets[i + 1]); only orientations with a type of positive utility.
struct PositionRating {
  std::vector<int> orientations;
  std::vector<int> offsets;
  std::vector<TypeScore> scores;
  void clear();
};

class PositionRater {
 public:
  // `target_types`: type indices to search (empty = all). Throws std::invalid_argument for
  // invalid parameters or an empty orientation set.
  PositionRater(const PredictedPoses& poses, const std::vector<int>& target_types,
                std::vector<OrientationSample> orientations, const NbvParameters& params);

  // The per-position buffers of rate(); one per thread rating positions at once.
  struct Scratch {
    explicit Scratch(const PositionRater& rater);
    Scratch() = default;
    std::vector<double> acc_u;
    std::vector<int> acc_n;
    std::vector<std::uint8_t> touched_flag;
    std::vector<int> touched;
  };

  // Rates all orientations at floor position xy into `out`. Returns false (and leaves `out`
  // empty) when no searchable pose is within reach: the position is pruned (Algo. 2 line 2).
  bool rate(const Eigen::Vector2d& xy, PositionRating& out);
  // The same with the caller's buffers: safe to call from several threads, one Scratch each.
  bool rate(const Eigen::Vector2d& xy, Scratch& scratch, PositionRating& out) const;

  const std::vector<OrientationSample>& orientations() const { return orientations_; }
  // The pivot height of orientation q (it depends on the tilt through the mount).
  double pivotZ(int q) const { return frames_[q].z; }
  // Sum of t(o) over the target types that have poses.
  double totalRuntime() const { return total_runtime_; }
  // Searchable poses (target type, at least one active line or no lines at all).
  std::size_t searchablePoses() const { return px_.size(); }
  double reach() const { return reach_; }

 private:
  struct Frame {
    Eigen::Matrix3d R_WP;  // columns: view axis, left, up
    double z = 0;          // pivot height
    double dz = 0;         // z - z_ref
  };
  int cellOfDirection(const Eigen::Vector3d& dir) const;
  int bandOf(double dist) const;

  NbvParameters params_;
  std::vector<OrientationSample> orientations_;
  // ua and un as functions of their angles' cosines, ud of the distance from the middle depth
  // (no acos, cos in the inner loop)
  RaisedCosineOfCosine side_shape_, normal_shape_;
  RaisedCosineShape depth_shape_;
  std::vector<Frame> frames_;
  int type_count_ = 0;
  std::vector<double> runtime_;  // per type
  double total_runtime_ = 0;
  double z_ref_ = 0, reach_ = 0, d0_ = 0;
  std::vector<double> band_lo_;  // lower distance of each band
  bool counts_needed_ = false;    // the mean aggregation divides by culled pose counts
  bool lines_prefilter_ = false;  // skip poses no line of sight can see from the position
  std::vector<double> line_skip_cos_;  // per band: below this best cosine, un = 0 everywhere

  // Searchable poses, structure of arrays, in the uniform grid's cell order.
  std::vector<double> px_, py_, pz_;
  std::vector<int> ptype_;
  std::vector<int> line_begin_, line_end_;  // into lines_; begin == end: seen from everywhere
  std::vector<Eigen::Vector3d> lines_;      // active lines only

  // Uniform xy grid over the poses (cell = reach): the poses above are stored cell by cell,
  // cell c holding poses cell_start_[c] .. cell_start_[c + 1].
  Eigen::Vector2d grid_lo_ = Eigen::Vector2d::Zero();
  int grid_w_ = 0, grid_h_ = 0;
  std::vector<int> cell_start_;

  // Cube map: 6 faces x G x G cells, each a CSR list of orientation indices whose first
  // list_count_[cell * bands + band] items are the list of that distance band.
  static constexpr int kCubeCells = 16;
  std::vector<int> list_start_, list_items_, list_count_;

  Scratch scratch_;  // for the single-threaded rate()
};

}  // namespace asr::nbv

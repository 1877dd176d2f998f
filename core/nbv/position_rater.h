#pragma once
// Rates every candidate orientation at one robot position at once (paper Algo. 2 lines 4-9,
// the utility part): frustum culling and ua ud un per type. Built once per NBV estimation from
// the searchable poses and a ViewIndex; rating a position allocates nothing once its buffers
// have grown.
//
// Speed comes from three exact prefilters, none of which changes a rating:
// - a uniform xy grid over the poses finds those within reach of the position (the stereo
//   frustum's circumradius plus the camera offsets);
// - the ViewIndex's cube map lists, per direction cell and distance band, the orientations
//   whose frustum (or, when only utilities matter, whose ua cone) can contain a pose seen in
//   that direction, so each pose meets a handful of orientations instead of all of them;
// - a pose none of whose active lines of sight comes within reach of the threshold from the
//   position's rays (un = 0 in every orientation) adds no utility there and is skipped.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/oriented_box.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/object_set.h"
#include "core/nbv/occlusion.h"
#include "core/nbv/predicted_poses.h"
#include "core/nbv/view_index.h"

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
  // `target_types`: type indices to search (empty = all). `index` must outlive the rater and be
  // compatibleWith(params). A pose hidden behind one of `occluders` from an orientation's pivot
  // adds nothing there (core/nbv/occlusion.h). Throws std::invalid_argument for invalid
  // parameters, an incompatible index or an unknown target type.
  PositionRater(const PredictedPoses& poses, const std::vector<int>& target_types,
                const ViewIndex& index, const NbvParameters& params,
                const std::vector<OrientedBox>& occluders = {});

  // The per-position buffers of rate(); one per thread rating positions at once.
  struct Scratch {
    explicit Scratch(const PositionRater& rater);
    Scratch() = default;
    std::vector<double> acc_u;
    std::vector<int> acc_n;
    std::vector<std::uint8_t> touched_flag;
    std::vector<int> touched;
    // One pose's orientations whose frustum holds it, its depth x and squared distance from
    // the pivot in each; then the same for those where ua can be positive.
    std::vector<int> inside_q;
    std::vector<double> inside_x, inside_norm2;
  };

  // Rates all orientations at floor position xy into `out`. Returns false (and leaves `out`
  // empty) when no searchable pose is within reach: the position is pruned (Algo. 2 line 2).
  bool rate(const Eigen::Vector2d& xy, PositionRating& out);
  // The same with the caller's buffers: safe to call from several threads, one Scratch each.
  bool rate(const Eigen::Vector2d& xy, Scratch& scratch, PositionRating& out) const;

  const std::vector<OrientationSample>& orientations() const { return index_->orientations(); }
  // Sum of t(o) over the target types that have poses.
  double totalRuntime() const { return total_runtime_; }
  // Searchable poses (target type, at least one active line or no lines at all).
  std::size_t searchablePoses() const { return px_.size(); }

 private:
  const ViewIndex* index_;
  NbvParameters params_;
  int type_count_ = 0;
  std::vector<double> runtime_;  // per type
  double total_runtime_ = 0;

  // Searchable poses, structure of arrays, in the uniform grid's cell order.
  std::vector<double> px_, py_, pz_;
  std::vector<int> ptype_;
  // Active lines of sight only, structure of arrays, each pose's padded to an even count.
  std::vector<int> line_begin_, line_end_;  // begin == end: seen from everywhere
  std::vector<double> lines_x_, lines_y_, lines_z_;
  // The found objects' boxes (shared by copies of the rater) and, per searchable pose, those
  // that may hide it; empty without occluders.
  std::shared_ptr<const std::vector<OrientedBox>> occluder_boxes_;
  std::vector<PointOccluders> occluders_;

  // Uniform xy grid over the poses (cell = reach): the poses above are stored cell by cell,
  // cell c holding poses cell_start_[c] .. cell_start_[c + 1].
  Eigen::Vector2d grid_lo_ = Eigen::Vector2d::Zero();
  int grid_w_ = 0, grid_h_ = 0;
  std::vector<int> cell_start_;

  Scratch scratch_;  // for the single-threaded rate()
};

}  // namespace asr::nbv

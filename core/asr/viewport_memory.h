#pragma once
// The stored views of a run (paper Sec. VI-A): every view at which detection ran, with the
// object types searched there. They keep OBJECT_SEARCH from searching a view for the same
// objects twice, in two ways: NBV_SET_POINT_CLOUD replays them on each new cloud (updateSet per
// stored view; docs/original-system.md, NBV normal removal), and NBV_CALCULATION drops the types
// already searched at a stored view close to the NBV (filter_viewports; docs/original-system.md,
// World model viewports).

#include <vector>

#include "core/asr/state_machine_parameters.h"
#include "core/episode/identity_catalogue.h"
#include "core/geometry/oriented_box.h"
#include "core/geometry/pose.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/predicted_poses.h"

namespace asr {

struct StoredView {
  Pose3 X_WP = Pose3::Identity();  // camera pivot where the detection ran
  std::vector<TypeId> types;       // object types searched there
};

class ViewportMemory {
 public:
  void add(const Pose3& X_WP, std::vector<TypeId> types);
  const std::vector<StoredView>& views() const { return views_; }

  // The types of `types` (in their order) that no stored view within `distance` (m) of X_WP's
  // position and `angle` (rad, between the orientations) has searched.
  std::vector<TypeId> unsearchedTypes(const Pose3& X_WP, const std::vector<TypeId>& types,
                                      double distance, double angle) const;

  // Retires on `cloud` the lines every stored view V has looked along for its searched types
  // (retireLinesSeen by `test`, with the box `sizes` per cloud type; poses hidden behind
  // `occluders` from V keep theirs). Returns the number retired.
  int replayOn(nbv::PredictedPoses& cloud, const std::vector<Eigen::Vector3d>& sizes, SeenTest test,
               const nbv::NbvParameters& params, const std::vector<OrientedBox>& occluders) const;

 private:
  std::vector<StoredView> views_;
};

}  // namespace asr

#pragma once
// updateSet(V) (paper Sec. VI-B) as the detector sees: the simulated detector, like the
// original's, finds an object only when the eight corners of its box are inside the frustums,
// so a predicted pose counts as seen from a view only when its whole box is. nbv's updateSet
// tests the pose's centre alone; for a tall object at the edge of a view that retires lines
// along which the object could not have been detected, and one such view can drop the object
// from the search (docs/asr-loop.md). Lines are retired with nbv's angle rule otherwise.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/asr/state_machine_parameters.h"
#include "core/episode/identity_catalogue.h"
#include "core/geometry/oriented_box.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/predicted_poses.h"

namespace asr {

// The box size of every type of `cloud`, by type index, from the catalogue's object types.
// Throws std::out_of_range for a cloud type without a catalogue id.
std::vector<Eigen::Vector3d> boxSizesOf(const nbv::PredictedPoses& cloud,
                                        const IdentityCatalogue& catalogue);

// For every pose of a type in `types` (indices; empty = all) whose box of `sizes[type]`, centred
// on the pose, lies inside the stereo frustum of pivot X_WP (params.stereo_mode), retires each
// active line within params.update_angle_threshold of the reference direction
// (params.line_reference), unless the pose's centre is hidden from the pivot behind one of
// `occluders` (core/nbv/occlusion.h). Returns the number of lines retired.
int retireLinesSeenFrom(nbv::PredictedPoses& cloud, const Pose3& X_WP,
                        const std::vector<int>& types, const std::vector<Eigen::Vector3d>& sizes,
                        const nbv::NbvParameters& params,
                        const std::vector<OrientedBox>& occluders);

// updateSet(V) at pivot X_WP by `test`: retireLinesSeenFrom for WholeBox, nbv's updateSet on
// the poses' centres for Centre (the paper's). Returns the number of lines retired.
int retireLinesSeen(nbv::PredictedPoses& cloud, const Pose3& X_WP, const std::vector<int>& types,
                    const std::vector<Eigen::Vector3d>& sizes, SeenTest test,
                    const nbv::NbvParameters& params, const std::vector<OrientedBox>& occluders);

// NBV_UPDATE_POINT_CLOUD after a view searched for `types` (Sec. VI-B): updateSet(V_C) at the
// reached pivot X_WC by `test`; if that retires no line, `fallback`: updateSet(V_C) on the poses'
// centres, or (the paper's) updateSet(V_N) at the pivot X_WN of the NBV the robot was sent to.
// Returns the lines retired and sets `where` to the view that retired them, for the log.
int retireAfterSearch(nbv::PredictedPoses& cloud, const Pose3& X_WC, const Pose3& X_WN,
                      const std::vector<int>& types, const std::vector<Eigen::Vector3d>& sizes,
                      SeenTest test, UpdateFallback fallback, const nbv::NbvParameters& params,
                      const std::vector<OrientedBox>& occluders, std::string& where);

}  // namespace asr

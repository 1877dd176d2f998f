#pragma once
// The OBJECT_SEARCH sub-machine's own state (paper Sec. VI-B, Fig. 1): the cloud of predicted
// poses it searches, the next best view with the object types searched there, where the next
// NBV_UPDATE_POINT_CLOUD retires lines, and the views left that may retire none. The top level
// only hands it a new cloud (POSE_PREDICTION); the sub-machine's states (search_states.cpp) own
// the rest. Invariants: view() exists from NBV_CALCULATION's FoundNextBestView or
// ViewAlreadySearched on, until the next cloud; the retire-at-the-NBV request is consumed by the
// update that follows it.

#include <memory>
#include <vector>

#include "core/episode/identity_catalogue.h"
#include "core/nbv/nbv_estimator.h"
#include "core/nbv/predicted_poses.h"

namespace asr {

class ObjectSearch {
 public:
  // POSE_PREDICTION: a new cloud replaces the old one; the search starts over (no view yet).
  void start(nbv::PredictedPoses cloud);
  // NBV_SET_POINT_CLOUD: `attempts` views in a row may retire no line before the cloud is given
  // up (state_machine.remaining_attempts).
  void resetAttempts(int attempts) { attempts_left_ = attempts; }
  // A view retired no line: uses up an attempt; true when none is left.
  bool attemptsExhausted() { return --attempts_left_ <= 0; }

  nbv::PredictedPoses& cloud() { return cloud_; }
  const nbv::PredictedPoses& cloud() const { return cloud_; }

  // NBV_CALCULATION: the view to search next and the object types to search there. Shared with
  // the step record of the view (core/asr/step_record.h), never changed afterwards.
  void chooseView(std::shared_ptr<const nbv::NbvResult> nbv, std::vector<TypeId> types);
  // The chosen view; throws std::logic_error before chooseView.
  const nbv::NbvResult& view() const;
  const std::shared_ptr<const nbv::NbvResult>& sharedView() const { return view_; }
  const std::vector<TypeId>& viewTypes() const { return view_types_; }

  // The chosen view was not searched (searched before, or unreachable): the next update retires
  // lines at the NBV itself (updateSet(V_N)).
  void retireAtNbvNext() { retire_at_nbv_ = true; }
  // NBV_UPDATE_POINT_CLOUD: whether it retires at the NBV; clears the request.
  bool takeRetireAtNbv();

 private:
  nbv::PredictedPoses cloud_;
  std::shared_ptr<const nbv::NbvResult> view_;
  std::vector<TypeId> view_types_;  // the view's object set after filtering stored views
  bool retire_at_nbv_ = false;
  int attempts_left_ = 0;
};

}  // namespace asr

#pragma once
// Everything a picture of one NBV step needs (docs/rendering.md, Step pictures), recorded by the
// ASR loop after the detection at the step's view and handed to an observer: core fills it,
// sim/render draws it and recomputes nothing the loop knew. What does not change after recording
// (the run's NBV parameters, the estimate, the cloud) is shared, so copying a record copies no
// cloud.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/episode/answer.h"
#include "core/episode/robot_interface.h"
#include "core/geometry/oriented_box.h"
#include "core/nbv/nbv_estimator.h"
#include "core/nbv/predicted_poses.h"

namespace asr {

// The current best instance of one scene, for relation lines (paper Sec. IV footnote 2).
struct SceneSnapshot {
  std::string name;
  double confidence = 0;
  bool complete = false;
  Pose3 X_WF = Pose3::Identity();  // the scene reference
  std::vector<Detection> matched;  // objects in the instance
  int missing = 0;                 // objects of the scene not matched
  double presence = 0;             // the belief that the scene is present (presence_belief.h)
  bool asked = true;               // in the run's question
  SceneVerdict verdict = SceneVerdict::Undecided;
};

struct StepRecord {
  std::shared_ptr<const IdentityCatalogue> catalogue;  // the run's: names its types and objects
  int step = 0;           // 1-based, one per NBV estimate that led to a view
  int view = 0;           // 1-based: the run's view (RunReport::views) this step detected at
  std::string state;      // the state that recorded it
  double sim_time_s = 0;  // when recorded, since the run's start
  double wall_time_s = 0;
  RobotConfiguration before;   // configuration when the NBV was estimated
  CameraPoses cameras_before;  // the current view pair (drawn red)
  // The run's NBV parameters: the sensor model "inside the NBV" is judged with, the map
  // inflation the search used. One object per run.
  std::shared_ptr<const nbv::NbvParameters> nbv_parameters;
  std::shared_ptr<const nbv::NbvResult> nbv;  // the estimate: best view (blue), iteration samples
  std::vector<TypeId> searched_types;         // the NBV's object set
  // The cloud (with active flags) the NBV was rated on; its poses are bounding-box centres
  // (nbv::PredictedPose::X_WB).
  std::shared_ptr<const nbv::PredictedPoses> predictions;
  // The boxes that hid predictions from the NBV (found objects, core/nbv/occlusion.h): the
  // estimate's NbvProblem::occluders, so a picture that rates views again rates them the same.
  std::vector<OrientedBox> occluders;
  // The orientation error the cloud was widened by (rad; 0: the paper's narrow cloud).
  double widened_by = 0;
  // Per pose of `predictions`: 1 when its box centre lies inside the stereo frustum of the NBV's
  // best view (nbv_parameters' stereo mode), as updateSet(V_N) would see it (Sec. VI-B).
  std::vector<std::uint8_t> seen_from_nbv;
  RobotConfiguration reached;   // after moving
  CameraPoses cameras_reached;  // where the camera images are taken
  // The base positions driven so far (x, y, m), the start first: the planner's paths as the
  // robot followed them (Episode::path()).
  std::vector<Eigen::Vector2d> path_W;
  std::vector<Detection> detected;    // found at this step's view
  std::vector<Detection> found;       // found so far, this step included
  std::vector<SceneSnapshot> scenes;  // best instance per scene after this step
  // Direct search steps (state DIRECT_SEARCH; `nbv` holds the chosen view, `predictions` is
  // empty): the surface points no view had covered from any side, and those near predictions of
  // missing objects (core/asr/direct_search.h).
  bool direct_search = false;
  std::vector<Eigen::Vector3d> uncovered_W;
  std::vector<Eigen::Vector3d> promising_W;
};

using StepObserver = std::function<void(const StepRecord&)>;

// StepRecord::seen_from_nbv for `poses` and `nbv` (all 0 when the estimate found no view).
std::vector<std::uint8_t> posesSeenFromNbv(const nbv::PredictedPoses& poses,
                                           const nbv::NbvResult& nbv,
                                           const nbv::NbvParameters& params);

}  // namespace asr

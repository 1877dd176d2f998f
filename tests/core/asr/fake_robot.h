#pragma once
// A robot for the ASR loop's tests: moves are perfect and take distance / speed plus the turns,
// detection reports every placed object of a searched type whose whole box lies in both frustums
// of the current stereo pair (core's StereoFrustum) and which both cameras see along one of its
// lines of sight (the simulated detector's rules, without occlusion), each type costing its
// runtime.

#include <memory>
#include <string>
#include <vector>

#include "core/episode/robot_interface.h"
#include "core/scenario/scenario.h"

namespace asr::testing {

class FakeRobot : public RobotInterface {
 public:
  // Detections name objects of `catalogue` (the run's, made from `scenario`).
  FakeRobot(const Scenario& scenario, const Constellation& constellation,
            std::shared_ptr<const IdentityCatalogue> catalogue);

  RobotConfiguration configuration() const override { return config_; }
  CameraPoses cameraPoses() const override;
  const OccupancyGrid& occupancyGrid() const override { return grid_; }
  double time() const override { return time_; }
  MoveResult moveTo(const RobotConfiguration& goal) override;
  DetectionResult detect(const std::vector<TypeId>& types) override;

  // The placed objects detect() would report from `at` with every type searched: the ground
  // truth's visible_from for oracle tests.
  std::vector<ObjectId> visibleFrom(const RobotConfiguration& at) const;

  bool refuse_moves = false;  // every move is Unreachable
  // Each move reports its drive as points every trace_spacing_m along the straight line (as
  // the simulated robot traces the planner's path); 0: no trace, as a robot that keeps none.
  double trace_spacing_m = 0;
  std::vector<Detection> phantoms;  // reported by every detect call as well: false positives
  std::vector<std::vector<std::string>> searches;  // the types of every detect call, by name

 private:
  const Scenario& scenario_;
  const Constellation& constellation_;
  std::shared_ptr<const IdentityCatalogue> catalogue_;
  OccupancyGrid grid_;
  RobotConfiguration config_;
  double time_ = 0;
};

}  // namespace asr::testing

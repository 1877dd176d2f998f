#pragma once
// A robot for the ASR loop's tests: moves are perfect and take distance / speed plus the turns,
// detection reports every placed object of a searched type whose position lies in both frustums
// of the current stereo pair (core's StereoFrustum), each type costing its runtime.

#include <string>
#include <vector>

#include "core/asr/robot_interface.h"
#include "core/scenario/scenario.h"

namespace asr::testing {

class FakeRobot : public RobotInterface {
 public:
  FakeRobot(const Scenario& scenario, const Constellation& constellation);

  RobotConfiguration configuration() const override { return config_; }
  CameraPoses cameraPoses() const override;
  const OccupancyGrid& occupancyGrid() const override { return grid_; }
  double time() const override { return time_; }
  MoveResult moveTo(const RobotConfiguration& goal) override;
  DetectionResult detect(const std::vector<std::string>& types) override;

  bool refuse_moves = false;                        // every move is Unreachable
  std::vector<std::vector<std::string>> searches;  // the types of every detect call

 private:
  const Scenario& scenario_;
  const Constellation& constellation_;
  OccupancyGrid grid_;
  RobotConfiguration config_;
  double time_ = 0;
};

}  // namespace asr::testing

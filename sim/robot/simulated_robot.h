#pragma once
// The simulated robot (docs/simulator.md): asr::RobotInterface over a Bullet world of one
// constellation. moveTo plans on the floor map, drives the differential-drive base along the
// path at a fixed time step (the body never enters furniture), adds seeded positioning noise and
// aims the PTU at the goal's view centre; detect runs the simulated detector at the current
// stereo camera poses. Every action advances the simulated clock. Deterministic: the same
// scenario, constellation and seed give the same trajectory and detections.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/episode/robot_interface.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/clock/sim_clock.h"
#include "sim/detection/object_detector.h"
#include "sim/navigation/astar_planner.h"
#include "sim/navigation/laser_scan.h"
#include "sim/physics/collision_world.h"
#include "sim/robot/diff_drive_base.h"
#include "sim/robot/pan_tilt_unit.h"
#include "sim/robot/run_world.h"

namespace asr::sim {

class SimulatedRobot : public RobotInterface {
 public:
  // Copies the scenario and the constellation (a temporary is fine) and works in `world`, the
  // constellation's (buildRunWorld), which it shares; detections name objects of `catalogue`
  // (the run's, made from the same scenario). Starts at the constellation's robot_start.
  // Throws std::invalid_argument when the start pose collides or a parameter is invalid,
  // MeshLoadError when a mesh cannot be loaded.
  SimulatedRobot(const Scenario& scenario, const Constellation& constellation,
                 std::shared_ptr<const RunWorld> world,
                 std::shared_ptr<const IdentityCatalogue> catalogue, MeshLibrary& meshes,
                 std::uint64_t seed);
  // The same in a world of its own (buildRunWorld(scenario, constellation, meshes)) with a
  // catalogue of its own (catalogueOf(scenario, constellation)).
  SimulatedRobot(const Scenario& scenario, const Constellation& constellation, MeshLibrary& meshes,
                 std::uint64_t seed);

  RobotConfiguration configuration() const override;
  CameraPoses cameraPoses() const override;
  const OccupancyGrid& occupancyGrid() const override { return world_->floor; }
  double time() const override { return clock_.now(); }
  MoveResult moveTo(const RobotConfiguration& goal) override;
  // Throws std::out_of_range for a type id not of its catalogue.
  DetectionResult detect(const std::vector<TypeId>& types) override;

  // ---- sim-only accessors (rendering, tests, reports) ----
  const std::vector<Eigen::Vector2d>& pathDriven() const { return path_driven_; }  // x, y, m
  const std::vector<Eigen::Vector2d>& lastPlannedPath() const { return last_plan_; }
  LaserScan laserScan() const;
  const std::vector<PlacedObject>& trueObjects() const { return constellation_.objects; }
  const CollisionWorld& collisionWorld() const { return *world_->collision; }
  const IdentityCatalogue& catalogue() const { return *catalogue_; }
  const ObjectDetector& detector() const { return detector_; }
  const AStarPlanner& planner() const { return planner_; }
  const SimClock& clock() const { return clock_; }
  double distanceDriven() const { return distance_; }  // m, since the start
  // Whether the robot's body (a cylinder of robot.radius up to the PTU) collides at (x, y).
  bool bodyCollides(double x, double y) const;

  SimulatedRobot(const SimulatedRobot&) = delete;  // the detector points into the members
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

 private:
  const Robot& robot() const { return scenario_.robot; }
  void applyPositioningNoise();

  Scenario scenario_;
  Constellation constellation_;
  std::mt19937_64 rng_;
  std::shared_ptr<const RunWorld> world_;
  std::shared_ptr<const IdentityCatalogue> catalogue_;
  std::vector<ObjectId> object_ids_;  // of the detector's objects, by index
  double body_height_;
  AStarPlanner planner_;
  ObjectDetector detector_;
  DiffDriveBase base_;
  PanTiltDrive ptu_;
  SimClock clock_;
  std::vector<Eigen::Vector2d> path_driven_;
  std::vector<Eigen::Vector2d> last_plan_;
  double distance_ = 0;
};

}  // namespace asr::sim

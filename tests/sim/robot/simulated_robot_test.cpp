#include "sim/robot/simulated_robot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geometry/angles.h"
#include "core/scenario/scenario_catalogue.h"
#include "sim/robot/ptu_pose_correction.h"
#include "tests/sim/robot/sim_test_world.h"

namespace asr::sim {
namespace {

// The id of type "box" in the robot's catalogue.
TypeId boxOf(const SimulatedRobot& robot) { return *robot.catalogue().findType("box"); }

Scenario noiseFree() {
  Scenario s = testing::tableRoom();
  s.simulation.navigation.position_noise_m = 0;
  s.simulation.navigation.heading_noise_rad = 0;
  return s;
}

TEST(SimulatedRobot, StartsAtTheConstellationsStart) {
  MeshLibrary meshes;
  const SimulatedRobot robot(testing::tableRoom(), testing::southOfTable(), meshes, 7);
  const RobotConfiguration c = robot.configuration();
  EXPECT_DOUBLE_EQ(c.x, 3.0);
  EXPECT_DOUBLE_EQ(c.y, 0.8);
  EXPECT_NEAR(c.heading, M_PI / 2, 1e-12);
  EXPECT_EQ(robot.time(), 0.0);
  EXPECT_GT(robot.occupancyGrid().width(), 0);
}

TEST(SimulatedRobot, DrivesAroundTheTableToTheGoalWithoutCollision) {
  MeshLibrary meshes;
  const Scenario s = noiseFree();
  SimulatedRobot robot(s, testing::southOfTable(), meshes, 7);
  const RobotConfiguration goal{3.0, 3.2, -M_PI / 2, 0.1, -0.3};
  const MoveResult r = robot.moveTo(goal);
  ASSERT_EQ(r.status, MoveStatus::Reached) << r.message;
  EXPECT_LE(std::hypot(r.reached.x - goal.x, r.reached.y - goal.y),
            s.simulation.navigation.goal_tolerance_m + 1e-9);
  EXPECT_LE(std::abs(angleDifference(r.reached.heading, goal.heading)),
            s.simulation.navigation.goal_tolerance_rad + 1e-9);
  // Around the table (2.4 m straight through it; around it at least 2 * 1.3 m).
  EXPECT_GT(r.distance_m, 2.6);
  EXPECT_GT(r.duration_s, r.distance_m / s.robot.max_linear_speed);
  EXPECT_DOUBLE_EQ(robot.time(), r.duration_s);
  ASSERT_GE(robot.pathDriven().size(), 10u);
  for (const auto& p : robot.pathDriven())
    EXPECT_FALSE(robot.bodyCollides(p.x(), p.y())) << p.transpose();
}

// The planner's path as followed, not a straight line: the table (x 2..4, y 1.6..2.4) stands
// between the start and the goal.
TEST(SimulatedRobot, AMoveReportsThePathItDroveAroundTheTable) {
  MeshLibrary meshes;
  SimulatedRobot robot(noiseFree(), testing::southOfTable(), meshes, 7);
  const Eigen::Vector2d start(robot.configuration().x, robot.configuration().y);
  const MoveResult r = robot.moveTo(RobotConfiguration{3.0, 3.2, -M_PI / 2, 0, 0});
  ASSERT_EQ(r.status, MoveStatus::Reached) << r.message;
  ASSERT_GE(r.path_W.size(), 10u);
  EXPECT_EQ(r.path_W.back(), Eigen::Vector2d(r.reached.x, r.reached.y));
  // The robot's whole trace is the start and this move's.
  ASSERT_EQ(robot.pathDriven().size(), r.path_W.size() + 1);
  EXPECT_TRUE(std::equal(r.path_W.begin(), r.path_W.end(), robot.pathDriven().begin() + 1));
  double length = (r.path_W.front() - start).norm();
  double farthest_x = 0;
  for (std::size_t i = 0; i < r.path_W.size(); ++i) {
    if (i > 0) length += (r.path_W[i] - r.path_W[i - 1]).norm();
    farthest_x = std::max(farthest_x, std::abs(r.path_W[i].x() - 3.0));
    EXPECT_FALSE(robot.bodyCollides(r.path_W[i].x(), r.path_W[i].y())) << i;
  }
  EXPECT_GT(farthest_x, 1.0 + 0.3);  // past the table's end, by the robot's radius
  // Points every 5 cm of the drive: chords of the distance driven, close to it.
  EXPECT_LE(length, r.distance_m + 1e-9);
  EXPECT_GT(length, 0.97 * r.distance_m);

  const MoveResult back = robot.moveTo(RobotConfiguration{3.0, 0.8, M_PI / 2, 0, 0});
  ASSERT_EQ(back.status, MoveStatus::Reached) << back.message;
  EXPECT_LE((back.path_W.front() - r.path_W.back()).norm(), 0.1);  // this move's drive alone
  const MoveResult stay = robot.moveTo(back.reached);
  EXPECT_TRUE(stay.path_W.empty());  // already there: the base did not move
}

TEST(SimulatedRobot, AGoalInsideTheTableIsUnreachableAndNothingMoves) {
  MeshLibrary meshes;
  SimulatedRobot robot(testing::tableRoom(), testing::southOfTable(), meshes, 7);
  const MoveResult r = robot.moveTo(RobotConfiguration{3.0, 2.0, 0, 0, 0});
  EXPECT_EQ(r.status, MoveStatus::Unreachable);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.path_W.empty());
  EXPECT_DOUBLE_EQ(r.reached.x, 3.0);
  EXPECT_DOUBLE_EQ(r.reached.y, 0.8);
  EXPECT_EQ(robot.time(), 0.0);
}

}  // namespace
}  // namespace asr::sim

namespace asr::sim {
namespace {

// The robot south of the table with the PTU aimed at the box on it.
Constellation lookingAtTheBox(const Scenario& s) {
  Constellation c = testing::southOfTable();
  const PanTilt aim = aimAt(s.robot, 3.0, 0.8, M_PI / 2, Eigen::Vector3d(3.0, 1.8, 0.85));
  c.robot_start.pan = aim.pan;
  c.robot_start.tilt = aim.tilt;
  return c;
}

TEST(SimulatedRobot, AnEnclosedGoalIsUnreachableAfterBoundedEffort) {
  Scenario s = testing::tableRoom();
  // A closed 1 m square of walls around (5, 3).
  for (const auto& [a, b] :
       std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{{{4.5, 2.5}, {5.5, 2.5}},
                                                                {{5.5, 2.5}, {5.5, 3.5}},
                                                                {{5.5, 3.5}, {4.5, 3.5}},
                                                                {{4.5, 3.5}, {4.5, 2.5}}})
    s.world.walls.push_back(WallSegment{a, b, 0.05, 1.0});
  MeshLibrary meshes;
  SimulatedRobot robot(s, testing::southOfTable(), meshes, 7);
  const MoveResult r = robot.moveTo(RobotConfiguration{5.0, 3.0, 0, 0, 0});
  EXPECT_EQ(r.status, MoveStatus::Unreachable);
  EXPECT_NE(r.message.find("no path"), std::string::npos) << r.message;
  EXPECT_EQ(robot.time(), 0.0);
  EXPECT_EQ(robot.pathDriven().size(), 1u);

  s.simulation.navigation.max_planner_expansions = 100;
  SimulatedRobot capped(s, testing::southOfTable(), meshes, 7);
  const MoveResult c = capped.moveTo(RobotConfiguration{1.0, 3.2, 0, 0, 0});
  EXPECT_EQ(c.status, MoveStatus::Unreachable);
  EXPECT_NE(c.message.find("expansion"), std::string::npos) << c.message;
}

TEST(SimulatedRobot, AMoveLongerThanTheMaximumDriveTimeIsAborted) {
  Scenario s = noiseFree();
  s.simulation.navigation.max_drive_time_s = 4.0;  // about 2 s turning, 2 s driving
  MeshLibrary meshes;
  SimulatedRobot robot(s, testing::southOfTable(), meshes, 7);
  const MoveResult r = robot.moveTo(RobotConfiguration{5.5, 0.5, 0, 0, 0});
  EXPECT_EQ(r.status, MoveStatus::Aborted);
  EXPECT_NE(r.message.find("drive time"), std::string::npos) << r.message;
  EXPECT_GT(r.distance_m, 0.3);
  EXPECT_NEAR(robot.clock().total(Activity::Driving), 4.0, 1e-9);
  EXPECT_FALSE(robot.bodyCollides(r.reached.x, r.reached.y));
}

TEST(SimulatedRobot, ThePtuIsClampedAtItsLimits) {
  MeshLibrary meshes;
  const Scenario s = noiseFree();
  SimulatedRobot robot(s, testing::southOfTable(), meshes, 7);
  const MoveResult r = robot.moveTo(RobotConfiguration{1.0, 1.0, 0.0, 1.2, -1.3});
  ASSERT_EQ(r.status, MoveStatus::Reached) << r.message;
  EXPECT_DOUBLE_EQ(r.reached.pan, s.robot.ptu.pan_max);
  EXPECT_DOUBLE_EQ(r.reached.tilt, s.robot.ptu.tilt_min);
  const MoveResult back = robot.moveTo(RobotConfiguration{1.0, 1.0, 0.0, -1.2, 1.3});
  EXPECT_DOUBLE_EQ(back.reached.pan, s.robot.ptu.pan_min);
  EXPECT_DOUBLE_EQ(back.reached.tilt, s.robot.ptu.tilt_max);
  // Only the PTU moved: pan 40 deg at 50 deg/s (tilt 70 deg at 50 deg/s is the slower axis).
  EXPECT_EQ(back.distance_m, 0.0);
  EXPECT_NEAR(back.duration_s,
              (s.robot.ptu.tilt_max - s.robot.ptu.tilt_min) / s.robot.ptu.tilt_speed, 1e-9);
}

TEST(SimulatedRobot, TheClockCountsDrivingPtuAndDetection) {
  MeshLibrary meshes;
  Scenario s = testing::tableRoom();
  s.object_types.front().detection_runtime_s = 1.5;
  s.simulation.detection.startup_s = 2.0;
  SimulatedRobot robot(s, testing::southOfTable(), meshes, 7);
  const MoveResult m = robot.moveTo(RobotConfiguration{1.0, 0.8, M_PI, 0.2, -0.2});
  ASSERT_EQ(m.status, MoveStatus::Reached) << m.message;
  EXPECT_NEAR(robot.time(), m.duration_s, 1e-12);
  EXPECT_GT(robot.clock().total(Activity::Driving), 2.0 / s.robot.max_linear_speed);
  const DetectionResult d = robot.detect({boxOf(robot), boxOf(robot)});  // a type is searched once
  EXPECT_DOUBLE_EQ(d.duration_s, 3.5);
  EXPECT_NEAR(robot.time(), m.duration_s + 3.5, 1e-12);
  EXPECT_DOUBLE_EQ(robot.clock().total(Activity::Detection), 3.5);
  EXPECT_NEAR(robot.clock().total(Activity::Driving) + robot.clock().total(Activity::Ptu) +
                  robot.clock().total(Activity::Detection),
              robot.time(), 1e-9);
  EXPECT_THROW(robot.detect({TypeId{99}}), std::out_of_range);  // not of the robot's catalogue
}

TEST(SimulatedRobot, WorksInTheRunsWorldAndNamesObjectsOfTheRunsCatalogue) {
  MeshLibrary meshes;
  const Scenario s = testing::tableRoom();
  const Constellation c = lookingAtTheBox(s);
  const auto world = buildRunWorld(s, c, meshes);
  const auto catalogue = std::make_shared<const IdentityCatalogue>(catalogueOf(s, c));
  SimulatedRobot robot(s, c, world, catalogue, meshes, 7);
  // One Bullet world and one floor map for the run: the robot's are the shared ones.
  EXPECT_EQ(&robot.collisionWorld(), world->collision.get());
  EXPECT_EQ(&robot.occupancyGrid(), &world->floor);
  EXPECT_EQ(&robot.catalogue(), catalogue.get());
  // The same map a robot in a world of its own rasterises.
  SimulatedRobot alone(s, c, meshes, 7);
  EXPECT_TRUE(alone.occupancyGrid() == world->floor);
  const DetectionResult d = robot.detect({*catalogue->findType("box")});
  ASSERT_EQ(d.detections.size(), 1u);
  EXPECT_EQ(d.detections[0].object, *catalogue->findObject("box", "1"));
}

TEST(SimulatedRobot, DetectsTheBoxItLooksAtWithTheTruePoseWithoutNoise) {
  MeshLibrary meshes;
  const Scenario s = testing::tableRoom();
  SimulatedRobot robot(s, lookingAtTheBox(s), meshes, 7);
  const DetectionResult d = robot.detect({boxOf(robot)});
  ASSERT_EQ(d.detections.size(), 1u);
  EXPECT_EQ(robot.catalogue().objectName(d.detections[0].object), "box/1");
  EXPECT_TRUE(d.detections[0].X_WO.isApprox(robot.trueObjects()[0].X_WO));
  // Turned away, it sees nothing.
  robot.moveTo(RobotConfiguration{3.0, 0.8, -M_PI / 2, 0, 0});
  EXPECT_TRUE(robot.detect({boxOf(robot)}).detections.empty());
}

TEST(SimulatedRobot, DetectionNoiseAndErrorRatesMatchTheirParameters) {
  MeshLibrary meshes;
  Scenario s = testing::tableRoom();
  auto& p = s.simulation.detection;
  p.position_noise_m = 0.01;
  p.orientation_noise_rad = 0.02;
  p.false_negative_rate = 0.25;
  p.false_positive_rate = 0.1;
  SimulatedRobot robot(s, lookingAtTheBox(s), meshes, 11);
  const Pose3 truth = robot.trueObjects()[0].X_WO;
  const int n = 2000;
  int found = 0, spurious = 0;
  double sq = 0, sum = 0;
  for (int i = 0; i < n; ++i) {
    for (const Detection& d : robot.detect({boxOf(robot)}).detections) {
      const Eigen::Vector3d e = d.X_WO.translation() - truth.translation();
      if (e.norm() > 0.1) {  // 10 sigma: a false positive
        ++spurious;
        continue;
      }
      ++found;
      sum += e.x() + e.y() + e.z();
      sq += e.squaredNorm();
    }
  }
  EXPECT_NEAR(double(found) / n, 0.75, 0.03);     // 3 standard errors
  EXPECT_NEAR(double(spurious) / n, 0.1, 0.025);  // the rare near false positive counts as found
  EXPECT_NEAR(sum / (3 * found), 0.0, 4 * 0.01 / std::sqrt(3.0 * found));
  EXPECT_NEAR(std::sqrt(sq / (3 * found)), 0.01, 0.0005);
}

TEST(SimulatedRobot, PositioningNoiseHasTheConfiguredSpread) {
  MeshLibrary meshes;
  Scenario s = testing::tableRoom();
  auto& nav = s.simulation.navigation;
  nav.position_noise_m = 0.04;
  nav.heading_noise_rad = 0.05;
  nav.goal_tolerance_m = 0.004;  // small against the noise: the error is the noise
  nav.goal_tolerance_rad = 0.003;
  SimulatedRobot robot(s, testing::southOfTable(), meshes, 5);
  const RobotConfiguration goals[] = {{1.5, 0.7, 0.0, 0, 0}, {4.5, 0.7, M_PI, 0, 0}};
  std::vector<double> ex, ey, eh;
  for (int i = 0; i < 120; ++i) {
    const RobotConfiguration& g = goals[i % 2];
    const MoveResult r = robot.moveTo(g);
    ASSERT_EQ(r.status, MoveStatus::Reached) << r.message;
    ex.push_back(r.reached.x - g.x);
    ey.push_back(r.reached.y - g.y);
    eh.push_back(angleDifference(r.reached.heading, g.heading));
  }
  auto rms = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s / v.size());
  };
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
  };
  // 120 samples: the sample spread is within about 20 % of sigma (3 standard errors).
  EXPECT_NEAR(rms(ex), 0.04, 0.2 * 0.04);
  EXPECT_NEAR(rms(ey), 0.04, 0.2 * 0.04);
  EXPECT_NEAR(rms(eh), 0.05, 0.2 * 0.05);
  EXPECT_NEAR(mean(ex), 0.0, 0.015);
  EXPECT_NEAR(mean(ey), 0.0, 0.015);
}

TEST(SimulatedRobot, TheSameSeedGivesTheSameTrajectoryAndDetections) {
  Scenario s = testing::tableRoom();
  s.simulation.detection.position_noise_m = 0.01;
  s.simulation.detection.false_positive_rate = 0.3;
  auto run = [&](std::uint64_t seed) {
    MeshLibrary meshes;
    SimulatedRobot robot(s, lookingAtTheBox(s), meshes, seed);
    std::vector<double> record;
    for (const auto& g : {RobotConfiguration{3.0, 3.2, -M_PI / 2, 0, -0.5},
                          RobotConfiguration{1.0, 1.0, 0.3, 0, -0.5},
                          RobotConfiguration{3.0, 0.8, M_PI / 2, 0, -0.57}}) {
      const MoveResult m = robot.moveTo(g);
      record.insert(record.end(), {m.reached.x, m.reached.y, m.reached.heading, m.reached.pan,
                                   m.reached.tilt, m.duration_s});
      for (const Detection& d : robot.detect({boxOf(robot)}).detections)
        record.insert(record.end(), d.X_WO.data(), d.X_WO.data() + 16);
    }
    for (const auto& p : robot.pathDriven()) record.insert(record.end(), {p.x(), p.y()});
    return record;
  };
  const std::vector<double> a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace asr::sim

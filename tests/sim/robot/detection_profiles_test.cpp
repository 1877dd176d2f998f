// The detection profiles at work in the simulated robot: `ideal` finds what it sees every time at
// its true pose; `original` misses about one detection in ten and adds centimetre noise, the same
// way for the same seed.
#include "sim/robot/simulated_robot.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/scenario/detection_profile.h"
#include "sim/evaluation/start_pose.h"
#include "sim/robot/run_world.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

struct Looks {
  int detections = 0;  // over every request
  double max_position_error = 0.0;
  std::vector<int> per_request;
};

// `requests` detections of every type from a view of C1's first object under `profile`, by a
// robot seeded with `seed`.
Looks look(DetectionProfile profile, std::uint64_t seed, int requests) {
  MeshLibrary meshes;
  Scenario s = loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml", meshes);
  s.simulation.detection = detectionSettings(profile);
  Constellation c = *s.findConstellation(1);
  const auto world = buildRunWorld(s, c, meshes);
  std::mt19937_64 rng(1);
  const auto view = StartPoses(s, c, *world, meshes).viewOf(0, rng, 2000);
  EXPECT_TRUE(view);
  if (!view) return {};
  c.robot_start = *view;
  SimulatedRobot robot(s, c, meshes, seed);
  std::vector<TypeId> all;
  for (int t = 0; t < robot.catalogue().typeCount(); ++t) all.push_back(TypeId{t});
  Looks out;
  for (int i = 0; i < requests; ++i) {
    const DetectionResult r = robot.detect(all);
    out.per_request.push_back(static_cast<int>(r.detections.size()));
    for (const Detection& d : r.detections) {
      ++out.detections;
      for (const PlacedObject& o : c.objects)
        if (o.type + "/" + o.id == robot.catalogue().objectName(d.object))
          out.max_position_error = std::max(out.max_position_error,
                                            (d.X_WO.translation() - o.X_WO.translation()).norm());
    }
  }
  return out;
}

TEST(DetectionProfiles, IdealFindsWhatItSeesEveryTimeWhereItIs) {
  const Looks ideal = look(DetectionProfile::Ideal, 3, 50);
  ASSERT_GT(ideal.detections, 0);
  for (int n : ideal.per_request) EXPECT_EQ(n, ideal.per_request.front());
  EXPECT_EQ(ideal.max_position_error, 0.0);
}

TEST(DetectionProfiles, OriginalMissesSomeDetectionsAndAddsNoiseTheSameWayForASeed) {
  const int requests = 200;
  const Looks a = look(DetectionProfile::Original, 3, requests);
  ASSERT_GT(a.detections, 0);
  const int most = *std::max_element(a.per_request.begin(), a.per_request.end());
  ASSERT_GT(most, 0);
  // Of most * requests chances, false_negative_rate 0.1 drops about a tenth.
  const double missed = 1.0 - double(a.detections) / (most * requests);
  EXPECT_GT(missed, 0.05);
  EXPECT_LT(missed, 0.16);
  EXPECT_GT(a.max_position_error, 0.005);  // 1 cm per axis
  EXPECT_LT(a.max_position_error, 0.08);

  const Looks again = look(DetectionProfile::Original, 3, requests);
  EXPECT_EQ(again.per_request, a.per_request);
  EXPECT_EQ(again.max_position_error, a.max_position_error);
  EXPECT_NE(look(DetectionProfile::Original, 4, requests).per_request, a.per_request);
}

}  // namespace
}  // namespace asr::sim

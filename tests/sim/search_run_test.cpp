// Runs of a batch on several threads at once, each with its own robot and run world but sharing
// the scenario, the scene models, the mesh library and the StaticWorld, report exactly what the
// same runs report one after another in worlds of their own.

#include "sim/search_run.h"

#include <gtest/gtest.h>

#include <thread>

#include "sim/io/scenario/scenario_loader.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/robot/static_world.h"

namespace asr::sim {
namespace {

bool sameConfiguration(const RobotConfiguration& a, const RobotConfiguration& b) {
  return a.x == b.x && a.y == b.y && a.heading == b.heading && a.pan == b.pan && a.tilt == b.tilt;
}

bool sameDetections(const std::vector<Detection>& a, const std::vector<Detection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].object == b[i].object) || a[i].X_WO.matrix() != b[i].X_WO.matrix()) return false;
  return true;
}

// Everything but wall times.
bool sameReport(const RunReport& a, const RunReport& b) {
  if (a.outcome != b.outcome || a.views.size() != b.views.size() ||
      a.scenes.size() != b.scenes.size() || a.transitions.size() != b.transitions.size() ||
      a.sim_time_s != b.sim_time_s || a.distance_m != b.distance_m ||
      !sameDetections(a.found, b.found))
    return false;
  for (std::size_t i = 0; i < a.views.size(); ++i) {
    const ViewRecord &u = a.views[i], &v = b.views[i];
    if (!sameConfiguration(u.goal, v.goal) || !sameConfiguration(u.reached, v.reached) ||
        u.searched_types != v.searched_types || !sameDetections(u.detections, v.detections) ||
        u.sim_time_s != v.sim_time_s)
      return false;
  }
  for (std::size_t i = 0; i < a.scenes.size(); ++i)
    if (a.scenes[i].name != b.scenes[i].name || a.scenes[i].confidence != b.scenes[i].confidence ||
        a.scenes[i].complete != b.scenes[i].complete)
      return false;
  for (std::size_t i = 0; i < a.transitions.size(); ++i) {
    const TransitionRecord &s = a.transitions[i], &t = b.transitions[i];
    if (s.state != t.state || s.outcome != t.outcome || s.next != t.next ||
        s.sim_time_s != t.sim_time_s || s.detail != t.detail)
      return false;
  }
  return true;
}

struct Job {
  int constellation;
  std::string strategy;
};

TEST(SearchRun, ParallelRunsFromOneStaticWorldReportWhatSeparateRunsReport) {
  MeshLibrary meshes;
  const Scenario s = loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml");
  const ism::SceneModelSet models = learnScenarioSceneModels(s);
  const StaticWorld statics(s, meshes);
  const std::vector<Job> jobs{{3, "asr"}, {4, "asr"}, {5, "asr"}, {3, "us"}};
  std::vector<RunReport> expected;
  for (const Job& j : jobs) {
    MeshLibrary own;  // as a separate process would
    expected.push_back(
        runSearch(s, *s.findConstellation(j.constellation), models, j.strategy, 1, own));
    ASSERT_FALSE(expected.back().views.empty());
  }

  constexpr int kThreads = 4;
  std::vector<int> wrong(kThreads, 0), done(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 2; ++round)
        for (std::size_t i = 0; i < jobs.size(); ++i) {
          const std::size_t k = (i + t) % jobs.size();  // the threads start on different jobs
          const Constellation& c = *s.findConstellation(jobs[k].constellation);
          const RunReport r =
              runSearch(s, c, models, jobs[k].strategy, 1, buildRunWorld(statics, s, c), meshes);
          wrong[t] += !sameReport(r, expected[k]);
          ++done[t];
        }
    });
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(done[t], 2 * int(jobs.size())) << "thread " << t;
    EXPECT_EQ(wrong[t], 0) << "thread " << t;
  }
}

}  // namespace
}  // namespace asr::sim

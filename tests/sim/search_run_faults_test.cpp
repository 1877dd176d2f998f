// Faults end cleanly (docs/simulator.md, "Detection" and "Navigation"): with pose noise, missed
// and false detections, or moves that the planner cannot make, every run of ASR and of the
// uninformed search ends (a named outcome, never an exception) within the state machine's limits
// of views and simulated time.
#include <gtest/gtest.h>

#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/scenario_checks.h"
#include "sim/search_run.h"

namespace asr::sim {
namespace {

struct Faulty {
  MeshLibrary meshes;
  Scenario s = loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml", meshes);
  ism::SceneModelSet models = learnScenarioSceneModels(s);
};

// A run may overrun the time limit by the one action it was in when the limit passed: a move
// (aborted after max_drive_time) and a detection of every type.
double allowedTime(const Scenario& s) {
  double detection = s.simulation.detection.startup_s;
  for (const auto& t : s.object_types) detection += t.detection_runtime_s;
  return s.parameters.state_machine.time_limit_s + s.simulation.navigation.max_drive_time_s +
         detection;
}

// Runs ASR and US in constellations 3-5 with three seeds each; returns how many transitions of
// all runs hold `mark` in their outcome or note (so the test can see that the fault happened).
int expectCleanEnds(Faulty& f, const std::string& what, const std::string& mark) {
  int marked = 0;
  for (int number : {3, 4, 5}) {
    for (const std::string strategy : {"asr", "us"}) {
      for (std::uint64_t seed : {1, 2, 3}) {
        RunReport r;
        try {
          r = runSearch(f.s, *f.s.findConstellation(number), f.models, strategy, seed, f.meshes);
        } catch (const std::exception& e) {
          ADD_FAILURE() << what << ", constellation " << number << ", " << strategy << ": "
                        << e.what();
          continue;
        }
        EXPECT_LE(r.sim_time_s, allowedTime(f.s)) << what;
        const int max_views = strategy == "asr" ? f.s.parameters.state_machine.max_views
                                                : UninformedSearchParams{}.max_views;
        EXPECT_LE(static_cast<int>(r.views.size()), max_views) << what;
        EXPECT_LE(r.found.size(), f.s.findConstellation(number)->objects.size()) << what;
        EXPECT_FALSE(r.transitions.empty());
        for (const auto& t : r.transitions)
          marked += t.outcome == mark || t.detail.find(mark) != std::string::npos;
      }
    }
  }
  return marked;
}

TEST(SearchRunFaults, NoisyMissedAndFalseDetectionsEndCleanly) {
  Faulty f;
  auto& d = f.s.simulation.detection;
  d.position_noise_m = 0.03;
  d.orientation_noise_rad = 0.08;
  d.false_negative_rate = 0.3;
  d.false_positive_rate = 0.3;
  // False positives outside the view pair were made, and rejected.
  EXPECT_GT(expectCleanEnds(f, "noisy detections", "outside the view pair"), 0);
}

TEST(SearchRunFaults, MovesThePlannerCannotMakeEndCleanly) {
  Faulty f;
  // A* gives up after a few cells: every move but the shortest fails as unreachable.
  f.s.simulation.navigation.max_planner_expansions = 20;
  EXPECT_GT(expectCleanEnds(f, "blocked moves", "move_failed"), 0);
}

}  // namespace
}  // namespace asr::sim

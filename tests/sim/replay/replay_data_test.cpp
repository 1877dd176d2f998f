// The replay page's data (sim/replay/replay_data.h) of real runs: every view of the report with
// its path, view pair and caption, ASR's step records on their views, none for a strategy without
// them, the world's meshes once each, and the same bytes for the same run.
#include "sim/replay/replay_data.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/strategies/registry.h"
#include "sim/io/scenario/scenario_loader.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/search_run.h"

namespace asr::sim {
namespace {

struct Recorded {
  RunReport report;
  std::vector<StepRecord> steps;
};

const Scenario& c1() {
  static const Scenario s = loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml");
  return s;
}

Recorded recorded(const std::string& strategy, MeshLibrary& meshes) {
  const Scenario& s = c1();
  static const ism::SceneModelSet models = learnScenarioSceneModels(s);
  Recorded r;
  AsrCallbacks callbacks;
  callbacks.on_step = [&](const StepRecord& step) { r.steps.push_back(step); };
  r.report = runSearch(s, s.constellations.front(), models, strategy, s.parameters.seed, meshes,
                       callbacks);
  return r;
}

nlohmann::json dataOf(const Recorded& r, const std::string& strategy, MeshLibrary& meshes) {
  const ReplayRun run{c1(),     c1().constellations.front(),   r.report, r.steps,
                      strategy, findStrategy(strategy).oracle, "C1"};
  return nlohmann::json::parse(replayDataJson(run, meshes));
}

TEST(ReplayData, HoldsEveryViewWithItsPathAndTheStepsOnTheirViews) {
  MeshLibrary meshes;
  const Recorded r = recorded("asr", meshes);
  ASSERT_FALSE(r.steps.empty());
  const nlohmann::json d = dataOf(r, "asr", meshes);

  EXPECT_EQ(d["format"], 1);
  EXPECT_EQ(d["room"][0], c1().world.room_size.x());
  EXPECT_EQ(d["objects"].size(), c1().constellations.front().objects.size());
  EXPECT_FALSE(d["walls"].empty());
  EXPECT_FALSE(d["furniture"].empty());
  // The path as driven, to the millimetre, two numbers per point.
  ASSERT_EQ(d["path"].size(), 2 * r.report.path_W.size());
  for (std::size_t i = 0; i < r.report.path_W.size(); ++i) {
    EXPECT_NEAR(d["path"][2 * i].get<double>(), r.report.path_W[i].x(), 5e-4);
    EXPECT_NEAR(d["path"][2 * i + 1].get<double>(), r.report.path_W[i].y(), 5e-4);
  }
  ASSERT_EQ(d["views"].size(), r.report.views.size());
  std::set<int> step_views;
  for (const StepRecord& s : r.steps) step_views.insert(s.view);
  for (std::size_t i = 0; i < r.report.views.size(); ++i) {
    SCOPED_TRACE(i);
    const nlohmann::json& v = d["views"][i];
    EXPECT_EQ(v["path_end"], r.report.views[i].path_end);
    EXPECT_EQ(v["cameras"].size(), 2u);  // the stereo pair
    EXPECT_EQ(v["cameras"][0].size(), 7u);
    EXPECT_EQ(v["robot"].size(), 3u);
    EXPECT_EQ(v["detected"].size(), r.report.views[i].detections.size());
    ASSERT_FALSE(v["caption"].empty());
    EXPECT_EQ(v.contains("step"), step_views.count(static_cast<int>(i) + 1) == 1);
  }
  const StepRecord& first = r.steps.front();
  const nlohmann::json& step = d["views"][first.view - 1]["step"];
  EXPECT_EQ(step["number"], first.step);
  ASSERT_EQ(step["predictions"].size(), first.predictions->size());
  for (const nlohmann::json& p : step["predictions"]) {
    const int type = p[0];
    ASSERT_GE(type, 0);
    ASSERT_LT(type, static_cast<int>(d["types"].size()));
    EXPECT_EQ(p[3].get<std::string>().size(), d["types"][type]["lines"].size());
  }
  EXPECT_EQ(step["scenes"].size(), first.scenes.size());
  const std::string caption = d["views"][first.view - 1]["caption"][0];
  EXPECT_EQ(caption.rfind("Step 1  |  view ", 0), 0u) << caption;
  // Meshes once each: the robot's three parts and the types' and furniture's own.
  const int base = d["robot"]["base"];
  EXPECT_LT(base, static_cast<int>(d["meshes"].size()));
  for (const nlohmann::json& m : d["meshes"]) {
    EXPECT_EQ(m["positions"].size() % 3, 0u);
    EXPECT_EQ(m["indices"].size() % 3, 0u);
  }
}

TEST(ReplayData, AStrategyWithoutStepRecordsStillHasTheWorldThePathAndEveryView) {
  MeshLibrary meshes;
  const Recorded r = recorded("coverage", meshes);
  ASSERT_TRUE(r.steps.empty());
  ASSERT_GE(r.report.views.size(), 2u);
  const nlohmann::json d = dataOf(r, "coverage", meshes);
  ASSERT_EQ(d["views"].size(), r.report.views.size());
  for (const nlohmann::json& v : d["views"]) {
    EXPECT_FALSE(v.contains("step"));
    EXPECT_EQ(v["caption"][0].get<std::string>().rfind("View ", 0), 0u);
  }
  EXPECT_GT(d["path"].size(), 2 * r.report.views.size());  // traced between the views
  EXPECT_FALSE(d["objects"].empty());
}

TEST(ReplayData, TheSameRunGivesTheSameBytes) {
  MeshLibrary meshes;
  const Recorded a = recorded("asr", meshes), b = recorded("asr", meshes);
  const std::string one = replayDataJson(
      {c1(), c1().constellations.front(), a.report, a.steps, "asr", false, "C1"}, meshes);
  MeshLibrary other;
  const std::string two = replayDataJson(
      {c1(), c1().constellations.front(), b.report, b.steps, "asr", false, "C1"}, other);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one.find("-0,"), std::string::npos);  // no negative zero
}

TEST(ReplayData, TheOracleSaysItSawTheGroundTruth) {
  MeshLibrary meshes;
  const Recorded r = recorded("oracle", meshes);
  const nlohmann::json d = dataOf(r, "oracle", meshes);
  bool said = false;
  for (const nlohmann::json& line : d["summary"])
    said |= line.get<std::string>().find("ground truth") != std::string::npos;
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace asr::sim

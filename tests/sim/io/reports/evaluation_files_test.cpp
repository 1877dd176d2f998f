#include "sim/io/reports/evaluation_files.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace asr::sim {
namespace {

TEST(EvaluationFiles, RunRecordLinesRoundTrip) {
  evaluation::RunRecord r;
  r.family = "group";
  r.magnitude = 1.5;
  r.variant = 12;
  r.seed = (std::uint64_t{1} << 53) - 1;
  r.strategy = "us";
  r.outcome = "time_limit";
  r.views = 244;
  r.objects_found = 5;
  r.objects_total = 7;
  r.scenes_complete = 1;
  r.scenes_total = 2;
  r.sim_time_s = 3601.123456789012;
  r.wall_time_s = 0.125;
  r.start_object = "cup/1";
  r.note = "turned: table_b";
  r.recognised_scenes = {"breakfast"};
  const std::string line = runRecordLine(r);
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  const auto j = nlohmann::json::parse(line);
  for (const char* key : {"family", "magnitude", "variant", "seed", "strategy", "outcome", "views",
                          "objects_found", "objects_total", "scenes_complete", "scenes_total",
                          "sim_time_s", "wall_time_s", "recognised_scenes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(runRecordLine(parseRunRecordLine(line.substr(0, line.size() - 1))), line);
}

// Scene presence: written with the decision, whether it was right and the run's Brier score; read
// back (those derived again); a line without it (written before it existed) still reads.
TEST(EvaluationFiles, ScenePresenceRoundTrips) {
  evaluation::RunRecord r;
  r.family = "presence";
  r.strategy = "asr";
  r.outcome = "all_scenes_recognized";
  r.scene_presence = {{"a", true, 0.75, true}, {"b", false, 1.0, false}};
  const std::string line = runRecordLine(r);
  const auto j = nlohmann::json::parse(line);
  EXPECT_NEAR(j["brier"].get<double>(), (0.0625 + 1.0) / 2, 1e-12);
  EXPECT_EQ(j["scene_presence"][0]["p_from"], "strategy");
  EXPECT_EQ(j["scene_presence"][1]["p_from"], "answer");
  EXPECT_EQ(j["scene_presence"][1]["decided_present"], true);
  EXPECT_EQ(j["scene_presence"][1]["right"], false);
  const evaluation::RunRecord back = parseRunRecordLine(line.substr(0, line.size() - 1));
  ASSERT_EQ(back.scene_presence.size(), 2u);
  EXPECT_EQ(back.scene_presence[0].predicted, 0.75);
  EXPECT_TRUE(back.scene_presence[0].from_strategy);
  EXPECT_FALSE(back.scene_presence[1].present);
  EXPECT_EQ(runRecordLine(back), line);

  auto old = j;
  old.erase("scene_presence");
  old.erase("brier");
  EXPECT_TRUE(parseRunRecordLine(old.dump()).scene_presence.empty());
  old["scene_presence"] = {{{"scene", "a"}, {"present", true}, {"p", 1.0}, {"p_from", "guess"}}};
  EXPECT_THROW(parseRunRecordLine(old.dump()), std::invalid_argument);
}

// The summary and the report carry the presence scores of every cell.
TEST(EvaluationFiles, SummaryAndReportHoldThePresenceScores) {
  evaluation::RunRecord r;
  r.family = "presence";
  r.strategy = "asr";
  r.outcome = "all_scenes_recognized";
  r.sim_time_s = 42;
  r.scene_presence = {{"a", true, 0.75, true}, {"b", false, 0.0, true}};
  const auto summary = evaluation::summarise({r}, "presence", {0.0}, {"asr"});
  const BatchIdentity id{"k.yaml", "kitchen", contentHash("x"), 1,  "presence", {0.0},
                         1,        1,         {"asr"},          {}, "ideal",    {}};
  const auto j = nlohmann::json::parse(summaryJson(id, summary));
  const auto& p = j["cells"][0]["presence"];
  EXPECT_EQ(p["scene_decisions"], 2);
  EXPECT_EQ(p["right"], 2);
  EXPECT_NEAR(p["brier_mean"].get<double>(), 0.0625 / 2, 1e-12);
  EXPECT_EQ(p["time_to_answer_s"]["median"], 42.0);
  EXPECT_NEAR(p["reliability"]["ece"].get<double>(), 0.125, 1e-12);  // (1/2) |0.75 - 1|
  EXPECT_EQ(p["reliability"]["bins"][7]["count"], 1);
  EXPECT_TRUE(p["reliability"]["bins"][3]["mean_predicted"].is_null());
  const std::string md = reportMarkdown(id, summary);
  EXPECT_NE(md.find("| 0.00 | asr | 2 / 2 = 100 % ["), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.00 | asr | [0.7, 0.8) | 1 | 0.750 | 1.000 |"), std::string::npos) << md;
}

// A batch.json written before detection profiles existed reads as the ideal profile.
TEST(EvaluationFiles, ABatchWithoutDetectionReadsAsIdeal) {
  const BatchIdentity id{"a.yaml", "C2", contentHash("x"), 3,  "shift",    {1.0},
                         10,       1,    {"asr"},          {}, "original", {}};
  auto j = nlohmann::json::parse(batchIdentityJson(id));
  EXPECT_EQ(j["detection"]["profile"], "original");
  j.erase("detection");
  const BatchIdentity old = parseBatchIdentity(j.dump(), "batch.json");
  EXPECT_EQ(old.detection_profile, "ideal");
  EXPECT_TRUE(old.detection_keys_off_profile.empty());
}

TEST(EvaluationFiles, TheReportNamesTheDetectionProfileAndTheKeysOffIt) {
  const BatchIdentity id{
      "a.yaml", "C2", contentHash("x"), 3,  "shift",    {1.0},
      10,       1,    {"asr"},          {}, "original", {"false_negative_rate", "frustum_mode"}};
  const std::string md = reportMarkdown(id, evaluation::summarise({}, "shift", {1.0}, {"asr"}));
  EXPECT_NE(md.find("detection profile `original` with the scenario's own "
                    "`false_negative_rate`, `frustum_mode`"),
            std::string::npos)
      << md;
}

TEST(EvaluationFiles, BadLinesAreRejected) {
  EXPECT_THROW(parseRunRecordLine("{\"family\": \"shift\""), std::invalid_argument);
  EXPECT_THROW(parseRunRecordLine("{\"family\": \"shift\"}"), std::invalid_argument);
  EXPECT_THROW(parseRunRecordLine("[]"), std::invalid_argument);
}

TEST(EvaluationFiles, BatchIdentityRoundTripsAndNamesDifferences) {
  const BatchIdentity id{
      "a.yaml", "C2", contentHash("x"), 3,      "rotate",   {0.5, 1.0},
      100,      1,    {"asr"},          {2, 4}, "original", {"false_negative_rate"}};
  EXPECT_EQ(parseBatchIdentity(batchIdentityJson(id), "batch.json"), id);
  BatchIdentity other = id;
  other.scenario = "elsewhere/a.yaml";  // the path does not matter
  other.shard = {0, 4};
  std::string why;
  EXPECT_TRUE(id.sameBatch(other, why)) << why;
  other.scenario_hash = contentHash("y");
  EXPECT_FALSE(id.sameBatch(other, why));
  EXPECT_EQ(why, "the scenario files differ");
  other = id;
  other.detection_profile = "ideal";
  EXPECT_FALSE(id.sameBatch(other, why));
  EXPECT_EQ(why, "the detection settings differ");
  other = id;
  other.detection_keys_off_profile.clear();
  EXPECT_FALSE(id.sameBatch(other, why));
  EXPECT_EQ(why, "the detection settings differ");
  EXPECT_THROW(parseBatchIdentity("{}", "batch.json"), std::invalid_argument);
  EXPECT_EQ(contentHash(""), "cbf29ce484222325");  // FNV-1a 64 offset basis
  EXPECT_EQ(contentHash("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace asr::sim

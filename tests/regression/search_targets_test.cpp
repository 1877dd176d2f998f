// The search targets of docs/evaluation.md ("Today's numbers") as bounds, on 100 seeded variants
// per family of C1 constellation 1 and C2 constellation 3, ASR and US, as `asr evaluate` runs
// them: every object found in at least 95 % (C1) and 90 % (C2) of ASR's runs, ASR's median views
// at most 3 times the unperturbed constellation's and at most a quarter of US's on the same
// variants. Bounds, not exact counts: the figures move when the search does, the targets stay.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/evaluation/batch_summary.h"
#include "sim/evaluation/variant_runs.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/scenario_checks.h"
#include "tests/regression/scenario_runs.h"

namespace asr::regression {
namespace {

constexpr int kVariants = 100;

struct TargetCase {
  std::string scenario;
  int constellation;
  std::string family;
  double min_all_objects;  // share of ASR's runs that find every object
};

std::string caseName(const ::testing::TestParamInfo<TargetCase>& info) {
  return info.param.scenario + "_c" + std::to_string(info.param.constellation) + "_" +
         info.param.family;
}

class SearchTargets : public ::testing::TestWithParam<TargetCase> {};

TEST_P(SearchTargets, HoldOnSeededVariants) {
  const TargetCase& t = GetParam();
  sim::MeshLibrary meshes;
  const Scenario s = sim::loadCheckedScenario(
      std::string(ASR_SOURCE_DIR) + "/scenarios/" + t.scenario + ".yaml", meshes);
  const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
  const sim::StaticWorld statics(s, meshes);
  const Constellation* base = s.findConstellation(t.constellation);
  ASSERT_NE(base, nullptr);
  const sim::BatchContext ctx{s, *base, models, meshes, statics};

  sim::BatchSpec spec;
  spec.family = *evaluation::parseFamily(t.family);
  spec.magnitudes = {evaluation::defaultMagnitude(spec.family)};
  spec.runs = kVariants;
  spec.seed = 1;
  spec.strategies = {"asr", "us"};
  std::vector<evaluation::RunRecord> records;
  for (const sim::VariantSpec& v : sim::batchVariants(spec)) {
    const sim::VariantRuns runs = sim::runVariant(ctx, spec, v);
    records.insert(records.end(), runs.records.begin(), runs.records.end());
  }
  const evaluation::BatchSummary summary =
      evaluation::summarise(records, t.family, spec.magnitudes, {"asr", "us"});
  ASSERT_EQ(summary.cells.size(), 2u);
  const evaluation::CellSummary& asr = summary.cells[0];
  const evaluation::CellSummary& us = summary.cells[1];
  ASSERT_EQ(asr.strategy, "asr");
  EXPECT_GE(asr.runs, kVariants - 2) << "variants placed";
  EXPECT_GE(asr.allObjectsRate(), t.min_all_objects)
      << asr.all_objects << " of " << asr.runs << " runs found every object";

  const double unperturbed =
      static_cast<double>(runScenario(t.scenario, t.constellation, "asr", 1).views.size());
  EXPECT_LE(asr.views.median, 3.0 * unperturbed)
      << "median views against " << unperturbed << " unperturbed";
  EXPECT_LE(asr.views.median, 0.25 * us.views.median) << "US's median " << us.views.median;
}

INSTANTIATE_TEST_SUITE_P(
    Families, SearchTargets,
    ::testing::Values(TargetCase{"C1", 1, "start", 0.95}, TargetCase{"C1", 1, "shift", 0.95},
                      TargetCase{"C1", 1, "group", 0.95}, TargetCase{"C1", 1, "rotate", 0.95},
                      TargetCase{"C2", 3, "start", 0.90}, TargetCase{"C2", 3, "shift", 0.90},
                      TargetCase{"C2", 3, "group", 0.90}, TargetCase{"C2", 3, "rotate", 0.90}),
    caseName);

// The kitchen made from story_1 (docs/evaluation.md, "The kitchen"): constellation k holds scene
// k alone; from 20 starts in front of its objects ASR recognises that scene (complete, confidence
// >= 0.85) in at least 90 % of the runs.
class KitchenTargets : public ::testing::TestWithParam<int> {};

TEST_P(KitchenTargets, EachSceneIsRecognisedFromItsStarts) {
  const int k = GetParam();
  sim::MeshLibrary meshes;
  const Scenario s =
      sim::loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/kitchen.yaml", meshes);
  ASSERT_GE(static_cast<int>(s.scenes.size()), k);
  const std::string scene = s.scenes[k - 1].name;
  const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
  const sim::StaticWorld statics(s, meshes);
  const Constellation* base = s.findConstellation(k);
  ASSERT_NE(base, nullptr);
  ASSERT_EQ(base->description.rfind(scene + " ", 0), 0u) << base->description;
  const sim::BatchContext ctx{s, *base, models, meshes, statics};

  sim::BatchSpec spec;
  spec.family = evaluation::Family::Start;
  spec.magnitudes = {0.0};
  spec.runs = 20;
  spec.seed = 1;
  spec.strategies = {"asr"};
  int placed = 0, recognised = 0;
  for (const sim::VariantSpec& v : sim::batchVariants(spec))
    for (const evaluation::RunRecord& r : sim::runVariant(ctx, spec, v).records) {
      if (!r.placed()) continue;
      ++placed;
      recognised += std::find(r.recognised_scenes.begin(), r.recognised_scenes.end(), scene) !=
                    r.recognised_scenes.end();
    }
  EXPECT_EQ(placed, 20);
  EXPECT_GE(recognised, 18) << scene << ": " << recognised << " of " << placed;
}

INSTANTIATE_TEST_SUITE_P(Scenes, KitchenTargets, ::testing::Values(1, 2, 3, 4));

}  // namespace
}  // namespace asr::regression

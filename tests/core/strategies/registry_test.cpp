#include "core/strategies/registry.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "core/scenario/scenario_catalogue.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

TEST(StrategyRegistry, ListsEveryStrategyOnceWithADescription) {
  std::set<std::string> names;
  for (const StrategyEntry& e : strategyRegistry()) {
    EXPECT_TRUE(names.insert(e.name).second) << e.name << " is registered twice";
    EXPECT_GT(std::string(e.description).size(), 20u) << e.name;
    EXPECT_NE(e.make, nullptr);
    EXPECT_NE(e.budget, nullptr);
  }
  for (const char* expected : {"asr", "asr-paper", "coverage", "us", "nearest-surface", "oracle"})
    EXPECT_TRUE(names.count(expected)) << expected;
  EXPECT_EQ(strategyNames(","), "asr,asr-paper,coverage,us,nearest-surface,oracle");
  EXPECT_FALSE(isOracle("asr"));
  EXPECT_TRUE(isOracle("oracle"));
  EXPECT_FALSE(isOracle("no-such-strategy"));
}

TEST(StrategyRegistry, AnUnknownNameIsRejectedNamingEveryStrategy) {
  try {
    findStrategy("greedy");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'greedy'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("nearest-surface"), std::string::npos);
  }
}

struct Inputs {
  Scenario scenario = tableScenario();
  ism::SceneModelSet models = learnModels(scenario);
  StrategyInputs inputs{std::make_shared<const IdentityCatalogue>(catalogueOf(scenario, models)),
                        scenario.known(),
                        models,
                        asrParametersOf(scenario),
                        {},
                        1,
                        {},
                        {}};
};

TEST(StrategyRegistry, BudgetsComeFromTheParameters) {
  Inputs in;
  in.inputs.params.max_views = 7;
  in.inputs.us.max_views = 300;
  EXPECT_EQ(findStrategy("asr").budget(in.inputs).max_views, 7);
  EXPECT_EQ(findStrategy("nearest-surface").budget(in.inputs).max_views, 7);
  EXPECT_EQ(findStrategy("us").budget(in.inputs).max_views, 300);
  EXPECT_EQ(findStrategy("us").budget(in.inputs).time_limit_s, in.inputs.params.time_limit_s);
}

// The truth reaches an oracle's factory alone.
const GroundTruth* seen_truth = nullptr;
std::unique_ptr<Strategy> remember(const StrategyInputs& in, const GroundTruth* truth) {
  seen_truth = truth;
  return findStrategy("asr").make(in, nullptr);
}

TEST(StrategyRegistry, GroundTruthReachesOraclesOnly) {
  Inputs in;
  const GroundTruth truth;
  const StrategyEntry search{"search", "a search that must not see the truth", false, &remember,
                             &scenarioBudget};
  const StrategyEntry oracle{"oracle", "a bound that sees the truth", true, &remember,
                             &scenarioBudget};
  seen_truth = &truth;
  EXPECT_NE(makeStrategy(search, in.inputs, &truth), nullptr);
  EXPECT_EQ(seen_truth, nullptr);
  EXPECT_NE(makeStrategy(oracle, in.inputs, &truth), nullptr);
  EXPECT_EQ(seen_truth, &truth);
  EXPECT_THROW(makeStrategy(oracle, in.inputs, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace asr::testing

// The transition table itself: unique rows, every state reachable and able to continue, every
// terminal outcome of the ASR loop present.
#include <gtest/gtest.h>

#include <set>

#include "core/asr/state_machine.h"

namespace asr {
namespace {

TEST(StateMachine, RowsAreUnique) {
  std::set<std::pair<int, int>> keys;
  for (const auto& t : kTransitions)
    EXPECT_TRUE(keys.insert({static_cast<int>(t.from), static_cast<int>(t.outcome)}).second)
        << stateName(t.from) << " " << outcomeName(t.outcome);
}

TEST(StateMachine, EveryStateIsReachableAndHasAWayOut) {
  std::set<State> reached{State::ObjectDetection};
  bool grew = true;
  while (grew) {
    grew = false;
    for (const auto& t : kTransitions)
      if (reached.count(t.from) && !t.to.terminal && reached.insert(t.to.state).second) grew = true;
  }
  EXPECT_EQ(static_cast<int>(reached.size()), kStateCount);
  for (int s = 0; s < kStateCount; ++s) {
    int rows = 0;
    for (const auto& t : kTransitions) rows += static_cast<int>(t.from) == s;
    EXPECT_GE(rows, 2) << stateName(static_cast<State>(s));
  }
}

TEST(StateMachine, TerminalOutcomesAreTheDocumentedOnes) {
  std::set<RunOutcome> results;
  for (const auto& t : kTransitions)
    if (t.to.terminal) results.insert(t.to.result);
  EXPECT_EQ(results, (std::set<RunOutcome>{RunOutcome::AllScenesRecognized,
                                           RunOutcome::PredictionsExhausted, RunOutcome::ViewLimit,
                                           RunOutcome::TimeLimit, RunOutcome::NothingDetected}));
}

TEST(StateMachine, LooksUpTransitions) {
  const auto t = transitionOf(State::SearchDetection, Outcome::NoObjectsFound);
  ASSERT_TRUE(t.has_value());
  EXPECT_FALSE(t->terminal);
  EXPECT_EQ(t->state, State::NbvUpdatePointCloud);
  EXPECT_FALSE(transitionOf(State::MoveToView, Outcome::FoundScenes).has_value());
  const auto e = transitionOf(State::ObjectDetection, Outcome::NoObjectsFound);
  ASSERT_TRUE(e && e->terminal);
  EXPECT_EQ(e->result, RunOutcome::NothingDetected);
}

TEST(StateMachine, NamesFollowThePaper) {
  EXPECT_STREQ(stateName(State::ObjectDetection), "OBJECT_DETECTION");
  EXPECT_STREQ(stateName(State::SearchDetection), "OBJECT_DETECTION");
  EXPECT_STREQ(machineOf(State::ObjectDetection), "ASR");
  EXPECT_STREQ(machineOf(State::SearchDetection), "OBJECT_SEARCH");
  EXPECT_STREQ(stateName(State::NbvUpdatePointCloud), "NBV_UPDATE_POINT_CLOUD");
  std::set<std::string> outcomes;
  for (int o = 0; o < kOutcomeCount; ++o) outcomes.insert(outcomeName(static_cast<Outcome>(o)));
  EXPECT_EQ(static_cast<int>(outcomes.size()), kOutcomeCount);
  EXPECT_EQ(outcomes.count("unknown"), 0u);
}

}  // namespace
}  // namespace asr

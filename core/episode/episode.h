#pragma once
// One search episode (docs/strategies.md): one strategy searching one world with one robot,
// within a budget. The episode owns the clock (simulated seconds since its start), the budget,
// the record of every look, the world model (every detection, repeated ones merged) and, at the
// end, the strategy's answer with the reason it ended. Strategies see it read-only
// (core/episode/strategy.h); the driver (runEpisode, or Python) calls look() and stop().

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/episode/answer.h"
#include "core/episode/budget.h"
#include "core/episode/detection_merge.h"
#include "core/episode/identity_catalogue.h"
#include "core/episode/look.h"
#include "core/episode/robot_interface.h"

namespace asr {

class Episode {
 public:
  // The clock starts at the robot's current time. Throws std::invalid_argument for a budget
  // without a view or time, or no catalogue.
  Episode(RobotInterface& robot, std::shared_ptr<const IdentityCatalogue> catalogue, Budget budget);

  // ---- what a strategy may read ----
  const IdentityCatalogue& catalogue() const { return *catalogue_; }
  const std::shared_ptr<const IdentityCatalogue>& sharedCatalogue() const { return catalogue_; }
  RobotConfiguration configuration() const { return robot_.configuration(); }
  CameraPoses cameras() const { return robot_.cameraPoses(); }
  // The floor map at the robot's height, not inflated.
  const OccupancyGrid& map() const { return robot_.occupancyGrid(); }
  double time() const { return robot_.time() - start_s_; }  // simulated s since the start
  const Budget& budget() const { return budget_; }
  int views() const { return views_; }  // looks whose detection ran
  const std::vector<LookResult>& looks() const { return looks_; }
  // The last look's result; nothing before the first.
  const LookResult* lastLook() const { return looks_.empty() ? nullptr : &looks_.back(); }
  // Every object detected so far, repeated detections merged (core/episode/detection_merge.h).
  const std::vector<ObjectEstimate>& worldModel() const { return world_model_; }
  double distance() const { return distance_m_; }  // m, driven by the base
  // The base positions driven (x, y, m): the start, then every move's trace (MoveResult::path_W)
  // ending where it stopped.
  const std::vector<Eigen::Vector2d>& path() const { return path_W_; }

  bool ended() const { return outcome_.has_value(); }
  // Why it ended (the strategy's reason, or ViewLimit / TimeLimit when the budget ended it).
  std::optional<RunOutcome> outcome() const { return outcome_; }
  const std::optional<Answer>& answer() const { return answer_; }

  // ---- what the driver does ----
  // Moves to look.goal (if any) and, when the robot got there, detects look.types. When the
  // budget is spent (max_views views, or the time limit reached) it ends the episode instead
  // and returns nothing. Throws std::logic_error once ended, std::invalid_argument for a type
  // not of the catalogue or a goal that is not finite.
  const LookResult* look(Look look);
  // Ends the episode with `answer` (outcome: answer.reason). Throws std::logic_error once ended,
  // or for all_scenes_recognized with a scene the answer calls incomplete.
  void stop(Answer answer);
  // The answer of a strategy the budget ended (after look() returned nothing).
  void setAnswer(Answer answer);

 private:
  RobotInterface& robot_;
  std::shared_ptr<const IdentityCatalogue> catalogue_;
  Budget budget_;
  double start_s_ = 0;
  int views_ = 0;
  double distance_m_ = 0;
  std::vector<Eigen::Vector2d> path_W_;
  std::vector<LookResult> looks_;
  std::vector<ObjectEstimate> world_model_;
  std::optional<RunOutcome> outcome_;
  std::optional<Answer> answer_;

  void merge(const std::vector<Detection>& detections);
  void extendPath(const MoveResult& move);
};

}  // namespace asr

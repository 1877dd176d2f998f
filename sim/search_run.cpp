#include "sim/search_run.h"

#include <stdexcept>
#include <utility>

#include "core/asr/surface_coverage.h"
#include "core/episode/episode.h"
#include "core/episode/run_episode.h"
#include "core/episode/score.h"
#include "core/robot/kinematics.h"
#include "core/scenario/detection_profile.h"
#include "core/scenario/scenario_catalogue.h"
#include "sim/robot/simulated_robot.h"

namespace asr::sim {
namespace {

// The objects `robot`'s detector reports from `at` when it neither errs nor misses.
std::vector<ObjectId> visibleFrom(const SimulatedRobot& robot, const Scenario& s,
                                  const RobotConfiguration& at) {
  std::vector<std::string> types;
  for (const ObjectType& t : s.object_types) types.push_back(t.name);
  const ObjectDetector& detector = robot.detector();
  std::vector<ObjectId> out;
  for (const std::size_t i : detector.visibleObjects(cameraPoses(s.robot.mount, at), types)) {
    const PlacedObject& o = *detector.objects()[i].placed;
    out.push_back(*robot.catalogue().findObject(o.type, o.id));
  }
  return out;
}

}  // namespace

std::uint64_t robotSeed(std::uint64_t seed) { return seed * 0x9E3779B97F4A7C15ULL + 1; }

AsrParameters searchParameters(const Scenario& s, const SearchOverrides& overrides) {
  AsrParameters params = asrParametersOf(s);
  if (overrides.aggregation) params.nbv.aggregation = *overrides.aggregation;
  return params;
}

GroundTruth groundTruthOf(const Constellation& c, const IdentityCatalogue& catalogue) {
  GroundTruth truth;
  for (const PlacedObject& o : c.objects) {
    const std::optional<ObjectId> id = catalogue.findObject(o.type, o.id);
    if (!id) throw std::invalid_argument("object " + o.type + "/" + o.id + " is not catalogued");
    truth.objects.push_back({*id, o.X_WO});
  }
  truth.present_scenes = c.present_scenes;
  return truth;
}

RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    const std::string& strategy, std::uint64_t seed, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks, const UninformedSearchParams& us_params,
                    const SearchOverrides& overrides) {
  return runSearch(s, c, models, strategy, seed, buildRunWorld(s, c, meshes), meshes, callbacks,
                   us_params, overrides);
}

SearchEpisode::SearchEpisode(const Scenario& s, const Constellation& c,
                             const ism::SceneModelSet& models, const std::string& budget_of,
                             std::uint64_t seed, std::shared_ptr<const RunWorld> world,
                             MeshLibrary& meshes, const AsrCallbacks& callbacks,
                             const UninformedSearchParams& us_params,
                             const SearchOverrides& overrides)
    : scenario_(s),
      us_params_(us_params),
      // The run's identities, from the scenario and its models: the robot's detections, the
      // strategy's ids and the report's names all come from this one catalogue.
      catalogue_(std::make_shared<const IdentityCatalogue>(catalogueOf(s, models, c))),
      inputs_{catalogue_, s.known(), models,    searchParameters(s, overrides),
              us_params,  seed,      callbacks, detectorModelOf(s.simulation.detection)} {
  const StrategyEntry& budget_entry = findStrategy(budget_of);
  auto robot =
      std::make_unique<SimulatedRobot>(s, c, std::move(world), catalogue_, meshes, robotSeed(seed));
  const SimulatedRobot& sim_robot = *robot;
  truth_ = groundTruthOf(c, *catalogue_);
  truth_.detection_startup_s = s.simulation.detection.startup_s;
  truth_.visible_from = [&sim_robot, &s](const RobotConfiguration& at) {
    return visibleFrom(sim_robot, s, at);
  };
  robot_ = std::move(robot);
  episode_ = std::make_unique<Episode>(*robot_, catalogue_, budget_entry.budget(inputs_));
}

SearchEpisode::~SearchEpisode() = default;

std::unique_ptr<Strategy> SearchEpisode::makeStrategy(const std::string& name) const {
  return asr::makeStrategy(findStrategy(name), inputs_, &truth_);
}

RunReport SearchEpisode::drive(Strategy& strategy, const std::function<void()>& before_action) {
  return scored(runEpisode(*episode_, strategy, before_action));
}

RunReport SearchEpisode::report(const StrategyLog& log, double wall_s) const {
  return scored(reportOf(*episode_, log, wall_s));
}

RunReport SearchEpisode::scored(RunReport report) const {
  report.score = scoreAnswer(*episode_->answer(), truth_);
  std::vector<CameraPoses> detected_from;
  for (const LookResult& l : episode_->looks())
    if (l.detected) detected_from.push_back(l.cameras);
  report.surfaces_seen = seenSampleFraction(surfaceTargets(scenario_.world, us_params_),
                                            detected_from, scenario_.robot.frustum);
  return report;
}

RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    const std::string& strategy, std::uint64_t seed,
                    std::shared_ptr<const RunWorld> world, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks, const UninformedSearchParams& us_params,
                    const SearchOverrides& overrides) {
  SearchEpisode run(s, c, models, strategy, seed, std::move(world), meshes, callbacks, us_params,
                    overrides);
  const std::unique_ptr<Strategy> searcher = run.makeStrategy(strategy);
  return run.drive(*searcher, callbacks.before_action);
}

}  // namespace asr::sim

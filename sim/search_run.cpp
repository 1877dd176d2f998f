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

RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    const std::string& strategy, std::uint64_t seed,
                    std::shared_ptr<const RunWorld> world, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks, const UninformedSearchParams& us_params,
                    const SearchOverrides& overrides) {
  const StrategyEntry& entry = findStrategy(strategy);
  // The run's identities, from the scenario and its models: the robot's detections, the
  // strategy's ids and the report's names all come from this one catalogue.
  const auto catalogue = std::make_shared<const IdentityCatalogue>(catalogueOf(s, models, c));
  const StrategyInputs inputs{
      catalogue, s.known(), models,    searchParameters(s, overrides),
      us_params, seed,      callbacks, detectorModelOf(s.simulation.detection)};
  SimulatedRobot robot(s, c, std::move(world), catalogue, meshes, robotSeed(seed));
  GroundTruth truth = groundTruthOf(c, *catalogue);
  truth.detection_startup_s = s.simulation.detection.startup_s;
  truth.visible_from = [&](const RobotConfiguration& at) { return visibleFrom(robot, s, at); };
  const std::unique_ptr<Strategy> searcher = makeStrategy(entry, inputs, &truth);
  Episode episode(robot, catalogue, entry.budget(inputs));
  RunReport report = runEpisode(episode, *searcher);
  report.score = scoreAnswer(*episode.answer(), truth);
  std::vector<CameraPoses> detected_from;
  for (const LookResult& l : episode.looks())
    if (l.detected) detected_from.push_back(l.cameras);
  report.surfaces_seen =
      seenSampleFraction(surfaceTargets(s.world, us_params), detected_from, s.robot.frustum);
  return report;
}

}  // namespace asr::sim

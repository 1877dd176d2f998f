#include "sim/evaluation/batch_run.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/evaluation/emplacement_family.h"
#include "core/evaluation/run_scores.h"
#include "core/scenario/detection_profile.h"
#include "core/strategies/registry.h"
#include "sim/evaluation/batch_executor.h"
#include "sim/evaluation/batch_output.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/io/scenario/variant_scenario.h"
#include "sim/robot/static_world.h"

namespace asr::sim {

BatchSpec checkedBatchSpec(const BatchOptions& opt, std::uint64_t scenario_seed) {
  BatchSpec spec;
  const auto family = evaluation::parseFamily(opt.family);
  if (!family)
    throw BatchInputError("--family: unknown family '" + opt.family +
                          "' (expected start, shift, group, rotate, drop, blind or presence)");
  spec.family = *family;
  spec.magnitudes = opt.magnitudes;
  if (spec.magnitudes.empty()) spec.magnitudes = {evaluation::defaultMagnitude(*family)};
  for (std::size_t i = 0; i < spec.magnitudes.size(); ++i) {
    if (const auto why = evaluation::magnitudeError(*family, spec.magnitudes[i]))
      throw BatchInputError("--magnitude " + std::to_string(spec.magnitudes[i]) + ": " + *why);
    for (std::size_t j = 0; j < i; ++j)
      if (spec.magnitudes[j] == spec.magnitudes[i])
        throw BatchInputError("--magnitude: " + std::to_string(spec.magnitudes[i]) +
                              " is given twice");
  }
  if (opt.runs < 1 || opt.runs > kMaxBatchRuns)
    throw BatchInputError("--runs must be within [1, " + std::to_string(kMaxBatchRuns) + "], got " +
                          std::to_string(opt.runs));
  if (opt.jobs < 1 || opt.jobs > kMaxBatchJobs)
    throw BatchInputError("--jobs must be within [1, " + std::to_string(kMaxBatchJobs) + "], got " +
                          std::to_string(opt.jobs));
  spec.runs = opt.runs;
  spec.seed = opt.seed.value_or(scenario_seed);
  if (opt.strategies.empty()) throw BatchInputError("--strategy: no strategy given");
  for (const std::string& name : opt.strategies) {
    try {
      findStrategy(name);
    } catch (const std::invalid_argument& e) {
      throw BatchInputError(std::string("--strategy: ") + e.what());
    }
    if (std::count(opt.strategies.begin(), opt.strategies.end(), name) > 1)
      throw BatchInputError("--strategy: '" + name + "' is given twice");
  }
  spec.strategies = opt.strategies;
  // The oracle is the bound every run's efficiency is measured against: always run, last.
  if (std::find(spec.strategies.begin(), spec.strategies.end(), evaluation::kOracleStrategy) ==
      spec.strategies.end())
    spec.strategies.push_back(evaluation::kOracleStrategy);
  try {
    spec.shard = evaluation::parseShard(opt.shard);
  } catch (const std::invalid_argument& e) {
    throw BatchInputError(std::string("--shard: ") + e.what());
  }
  return spec;
}

BatchResult runBatch(const BatchRequest& request, MeshLibrary& meshes, const BatchHooks& hooks) {
  const Scenario& s = request.scenario;
  const BatchSpec& spec = request.spec;
  const int number = request.constellation.value_or(s.constellations.front().number);
  const Constellation* base = s.findConstellation(number);
  if (base == nullptr)
    throw BatchInputError(request.scenario_path + ": no constellation " + std::to_string(number));
  if (base->objects.empty())
    throw BatchInputError(request.scenario_path + ": constellation " + std::to_string(number) +
                          " has no object to start in front of");

  std::ifstream in(request.scenario_path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const BatchIdentity id{request.scenario_path,
                         s.name,
                         contentHash(bytes.str()),
                         number,
                         evaluation::toString(spec.family),
                         spec.magnitudes,
                         spec.runs,
                         spec.seed,
                         strategyNames(spec),
                         spec.shard,
                         toString(s.simulation.detection.profile),
                         keysOffProfile(s.simulation.detection)};
  BatchResult result;
  result.dir = request.out_dir.empty()
                   ? std::filesystem::path("out/eval/" + s.name + "-" + id.family)
                   : request.out_dir;
  BatchOutput output(result.dir, id);  // throws BatchOutputError, writing nothing, on a mismatch
  if (!request.write_scenarios.empty())
    std::filesystem::create_directories(request.write_scenarios);

  std::vector<VariantSpec> todo;
  const auto all = batchVariants(spec);
  for (const auto& v : all)
    if (!output.done().count(v.number)) todo.push_back(v);
  result.variants_total = static_cast<int>(all.size());
  int successes = 0;
  for (const auto& r : output.records()) successes += r.allObjectsFound();
  if (hooks.on_start)
    hooks.on_start({result.dir, result.variants_total, static_cast<int>(all.size() - todo.size()),
                    static_cast<int>(all.size() * spec.strategies.size()),
                    static_cast<int>(output.records().size()), successes});

  const ism::SceneModelSet models = learnScenarioSceneModels(s);
  const StaticWorld statics(s, meshes);
  const BatchContext ctx{
      s, *base, models, meshes, statics, request.replays, result.dir / "replays"};
  std::vector<std::string> replays;
  runVariants(
      ctx, spec, todo, request.jobs,
      [&](const VariantRuns& v) {
        output.append(v.spec.number, v.records);
        if (!request.write_scenarios.empty() && v.placed) {
          const std::string name = variantName(s, spec, v.spec);
          writeFileAtomically(
              (request.write_scenarios / (name + ".yaml")).string(),
              variantScenarioYaml(s, v.constellation_yaml, name, v.spec.seed,
                                  request.write_scenarios, request.detection_override));
        }
        replays.insert(replays.end(), v.replays.begin(), v.replays.end());
        if (hooks.on_variant) hooks.on_variant(v);
      },
      hooks.stop);
  result.variants_done = static_cast<int>(output.done().size());
  result.records = output.records();
  sortRecords(id, result.records);
  result.stopped = result.variants_done < result.variants_total;
  if (!result.stopped) {
    result.paths = output.finish(request.formats);
    result.paths.insert(result.paths.end(), replays.begin(), replays.end());
  }
  return result;
}

}  // namespace asr::sim

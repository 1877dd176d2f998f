#pragma once
// One variant of a batch, placed and searched (docs/evaluation.md): its objects moved by the
// family, checked in its own Bullet world, a start drawn, then every strategy run in it with the
// variant's seed. Scene models are the scenario's, learnt once per batch.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/evaluation/run_record.h"
#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/evaluation/batch_plan.h"
#include "sim/evaluation/replay_choice.h"
#include "sim/robot/run_world.h"
#include "sim/robot/static_world.h"

namespace asr::sim {

// What every variant of a batch shares, built once per batch; read-only while variants run
// (MeshLibrary locks itself).
struct BatchContext {
  const Scenario& scenario;
  const Constellation& base;  // the constellation the variants vary
  const ism::SceneModelSet& models;
  MeshLibrary& meshes;
  const StaticWorld& statics;  // of `scenario`: each variant's world adds only its objects
  ReplayChoice replays = {};   // the runs whose replay page is written into replay_dir
  std::filesystem::path replay_dir = {};
};

struct VariantRuns {
  VariantSpec spec;
  std::vector<evaluation::RunRecord> records;  // one per strategy, in the spec's order
  bool placed = false;
  std::string constellation_yaml;  // placed only: the variant's constellation (variant_scenario.h)
  std::vector<std::string> replays;  // the replay pages written, in strategy order
};

// A variant placed (docs/evaluation.md, "Families"): its constellation as the scenario file of
// the variant holds it, and the Bullet world it was checked in; or why it cannot be placed.
struct PlacedVariant {
  std::shared_ptr<const RunWorld> world;  // null: unplaceable, `failure` says why
  std::string failure;
  Constellation constellation;     // read back from constellation_yaml
  std::string constellation_yaml;  // variant_scenario.h
  std::string start_object;        // the object the start faces, when one was chosen
  std::string note;                // what the family did (turned group, dropped, present scenes)
};

// Places the variant: the draws of runVariant before its runs, from the variant's seed.
PlacedVariant placeVariant(const BatchContext& ctx, const BatchSpec& spec,
                           const VariantSpec& variant);

// Places the variant and runs it. Throws only for internal errors (an unplaceable variant is a
// result: its records say kUnplaceable and why).
VariantRuns runVariant(const BatchContext& ctx, const BatchSpec& spec, const VariantSpec& variant);

// The variant's scenario name: "<scenario>-<family>-m<magnitude>-v<variant, 4 digits>".
std::string variantName(const Scenario& s, const BatchSpec& spec, const VariantSpec& variant);

}  // namespace asr::sim

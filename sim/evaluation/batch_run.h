#pragma once
// A whole batch evaluation, the same for `asr evaluate` and asr_sim.evaluate (docs/evaluation.md,
// docs/python.md): the options checked into a BatchSpec, the output folder opened (or resumed),
// the scenario's scene models learnt once, every variant still to do run on `jobs` threads and
// appended as it finishes, and the summary, report and plots written at the end. Printing is the
// caller's, through the hooks.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/evaluation/run_record.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/evaluation/batch_plan.h"
#include "sim/evaluation/replay_choice.h"
#include "sim/evaluation/variant_runs.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

// An option of a batch that cannot be run (unknown family, magnitude out of range, ...): bad input.
class BatchInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A batch as its user writes it; the CLI's flags and asr_sim.evaluate's arguments.
struct BatchOptions {
  std::string family;
  std::vector<double> magnitudes;  // empty: the family's default
  int runs = 0;
  std::optional<std::uint64_t> seed;    // nothing: the scenario's
  std::vector<std::string> strategies;  // names findStrategy knows; the oracle is added
  std::string shard = "0/1";
  int jobs = 1;
};

// At most this many variants per magnitude and threads: 100 000 variants of C2 with two
// strategies take about a day on one core and 40 MB of records (docs/evaluation.md, "Bounds").
inline constexpr int kMaxBatchRuns = 100000;
inline constexpr int kMaxBatchJobs = 256;

// The spec of `options` with the scenario's seed as the default; throws BatchInputError naming
// the option ("--family: ...", "--runs must be within ...").
BatchSpec checkedBatchSpec(const BatchOptions& options, std::uint64_t scenario_seed);

struct BatchRequest {
  std::string scenario_path;         // the file `scenario` was read from: hashed into batch.json
  const Scenario& scenario;          // with the run's detection profile applied
  std::optional<int> constellation;  // the one to vary; nothing: the first
  BatchSpec spec;
  int jobs = 1;
  std::filesystem::path out_dir;          // empty: out/eval/<scenario>-<family>
  std::filesystem::path write_scenarios;  // empty: no variant scenario files
  // The profile written variants replay with (the batch's --detection); nothing: the file's.
  std::optional<DetectionProfile> detection_override;
  // The plots' file formats (vector_canvas.h); PNG alone by default.
  std::vector<FigureFormat> formats{FigureFormat::Png};
  // The runs whose replay page goes to DIR/replays/ (replay_choice.h), as each variant finishes.
  ReplayChoice replays;
};

// Where a batch starts: what BatchHooks::on_start is told.
struct BatchStart {
  std::filesystem::path dir;
  int variants = 0;          // of the batch (its shard)
  int resumed_variants = 0;  // already in the folder: skipped
  int runs = 0;              // variants x strategies
  int done_runs = 0;         // already in the folder
  int successes = 0;         // among them, runs that found every object
};

struct BatchHooks {
  std::function<void(const BatchStart&)> on_start;     // once, before the first variant runs
  std::function<void(const VariantRuns&)> on_variant;  // after each is appended, in order
  std::function<bool()> stop;  // true: start no further variant (whole variants are kept)
};

struct BatchResult {
  std::filesystem::path dir;
  bool stopped = false;            // `stop` ended it before every variant was run
  std::vector<std::string> paths;  // every file of the folder, when not stopped; replays last
  std::vector<evaluation::RunRecord> records;  // every run of the folder, in run order
  int variants_done = 0;
  int variants_total = 0;
};

// Runs the batch. Throws BatchInputError for a constellation the scenario does not have or one
// without objects, BatchOutputError (batch_output.h) for a folder holding another batch, having
// written nothing.
BatchResult runBatch(const BatchRequest& request, MeshLibrary& meshes,
                     const BatchHooks& hooks = {});

}  // namespace asr::sim

#pragma once
// The files of `asr evaluate` (docs/evaluation.md, "Outputs"): batch.json (what the batch is, so
// that a rerun resumes it and shards can be merged), runs.jsonl (one line per run, appended as
// runs finish) and summary.json / report.md.

#include <cstdint>
#include <string>
#include <vector>

#include "core/evaluation/batch_summary.h"
#include "core/evaluation/run_record.h"
#include "core/evaluation/shard.h"

namespace asr::sim {

// What identifies a batch: two outputs with equal identities (apart from the shard) hold runs of
// the same command.
struct BatchIdentity {
  std::string scenario;       // the path given on the command line (informative only)
  std::string scenario_name;  // the scenario's name
  std::string scenario_hash;  // FNV-1a 64 of the scenario file's bytes, 16 hex digits
  int constellation = 0;
  std::string family;
  std::vector<double> magnitudes;
  int runs = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> strategies;
  evaluation::Shard shard;
  // The simulated detector (docs/simulator.md, "Detection profiles"): its profile, and the keys of
  // the scenario's simulation.detection that change it (keysOffProfile). A batch.json written
  // before profiles existed reads as "ideal" with none.
  std::string detection_profile = "ideal";
  std::vector<std::string> detection_keys_off_profile;

  // Whether the two describe the same command, shards aside; `why` names the first difference.
  bool sameBatch(const BatchIdentity& o, std::string& why) const;
  bool operator==(const BatchIdentity&) const = default;
};

// The FNV-1a 64 hash of `bytes` as 16 hex digits.
std::string contentHash(const std::string& bytes);

std::string batchIdentityJson(const BatchIdentity& id);
// Throws std::invalid_argument naming `path` when the text is not a batch.json.
BatchIdentity parseBatchIdentity(const std::string& text, const std::string& path);

// One runs.jsonl line, with its newline.
std::string runRecordLine(const evaluation::RunRecord& r);
// Throws std::invalid_argument for a line that is not a complete record.
evaluation::RunRecord parseRunRecordLine(const std::string& line);

std::string summaryJson(const BatchIdentity& id, const evaluation::BatchSummary& summary);
std::string reportMarkdown(const BatchIdentity& id, const evaluation::BatchSummary& summary);

}  // namespace asr::sim

#pragma once
// The output folder of a batch (docs/evaluation.md, "Outputs" and "Resuming"): batch.json says
// which batch it holds; runs.jsonl grows by whole variants as they finish, so a killed batch loses
// nothing finished and the same command run again skips what is there; summary.json, report.md
// and the plots are written, each atomically, once every run of the batch (or shard) is in.

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/evaluation/run_record.h"
#include "sim/evaluation/batch_plan.h"
#include "sim/io/reports/evaluation_files.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

// An output folder that cannot hold the batch, or shards that cannot be merged: bad input.
class BatchOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The runs of one folder, checked against its batch.json.
struct BatchRuns {
  BatchIdentity identity;
  std::vector<evaluation::RunRecord> records;  // whole variants only, in run order
  std::set<int> variants;                      // numbers of the variants held
};

// The variant number of `r` in the batch `id` (batch_plan.h); throws BatchOutputError for a record
// that is not of the batch (unknown magnitude or strategy, variant out of range, wrong seed).
int variantNumber(const BatchIdentity& id, const evaluation::RunRecord& r);

// Reads DIR/batch.json and DIR/runs.jsonl. A last line cut off by a kill, and the lines of a
// variant not all of whose strategies are in, are left out (`dropped` counts them). Throws
// BatchOutputError when there is no batch.json or a line is not of the batch.
BatchRuns readBatchRuns(const std::filesystem::path& dir, int* dropped = nullptr);

class BatchOutput {
 public:
  // Opens `dir` for the batch `id`: a new folder (or one without batch.json) gets batch.json;
  // a folder holding the same batch is resumed (its runs kept, a cut-off tail removed). Throws
  // BatchOutputError, having written nothing, when `dir` holds another batch.
  BatchOutput(const std::filesystem::path& dir, const BatchIdentity& id);

  const std::set<int>& done() const { return runs_.variants; }
  const std::vector<evaluation::RunRecord>& records() const { return runs_.records; }

  // Appends the records of one variant (number `number`) to runs.jsonl and flushes.
  void append(int number, const std::vector<evaluation::RunRecord>& records);

  // Writes summary.json, report.md and the plots success-rate, views, scores and reliability,
  // each in every format of `formats` (.png, .svg, .pdf), of the records held; returns the
  // paths of every file of the folder.
  std::vector<std::string> finish(const std::vector<FigureFormat>& formats = {
                                      FigureFormat::Png}) const;

 private:
  std::filesystem::path dir_;
  BatchRuns runs_;
  std::ofstream jsonl_;
};

// Sorts records into run order: by variant number, then strategy as the batch lists them.
void sortRecords(const BatchIdentity& id, std::vector<evaluation::RunRecord>& records);

// Writes the final files of `records` (batch `id`) into `dir`; returns their paths.
std::vector<std::string> writeBatchResults(const std::filesystem::path& dir,
                                           const BatchIdentity& id,
                                           const std::vector<evaluation::RunRecord>& records,
                                           const std::vector<FigureFormat>& formats);

// Merges the folders of the shards of one batch into `out`: the same batch.json (shard 0/1),
// runs.jsonl, summary and plots as one unsharded run writes (wall times aside). Throws
// BatchOutputError, having written nothing, when the folders are not every shard of one batch
// exactly once, or a shard is incomplete.
std::vector<std::string> mergeShards(const std::vector<std::filesystem::path>& dirs,
                                     const std::filesystem::path& out,
                                     const std::vector<FigureFormat>& formats = {
                                         FigureFormat::Png});

}  // namespace asr::sim

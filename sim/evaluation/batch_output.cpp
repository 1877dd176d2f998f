#include "sim/evaluation/batch_output.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/evaluation/batch_summary.h"
#include "core/evaluation/seeded_draws.h"
#include "sim/io/atomic_file.h"
#include "sim/render/evaluation_plots.h"
#include "sim/render/image_io.h"

namespace asr::sim {
namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BatchOutputError(path.string() + ": cannot open it");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int strategyIndex(const BatchIdentity& id, const std::string& strategy) {
  const auto it = std::find(id.strategies.begin(), id.strategies.end(), strategy);
  return it == id.strategies.end() ? -1 : static_cast<int>(it - id.strategies.begin());
}

// The variants of `id`'s shard: those whose number it holds.
std::set<int> shardVariants(const BatchIdentity& id) {
  std::set<int> out;
  const int total = static_cast<int>(id.magnitudes.size()) * id.runs;
  for (int n = 0; n < total; ++n)
    if (id.shard.holds(n)) out.insert(n);
  return out;
}

}  // namespace

int variantNumber(const BatchIdentity& id, const evaluation::RunRecord& r) {
  const auto m = std::find(id.magnitudes.begin(), id.magnitudes.end(), r.magnitude);
  if (r.family != id.family || m == id.magnitudes.end())
    throw BatchOutputError("a run of family " + r.family + " at magnitude " +
                           std::to_string(r.magnitude) + " is not of this batch");
  if (r.variant < 0 || r.variant >= id.runs || strategyIndex(id, r.strategy) < 0)
    throw BatchOutputError("run (variant " + std::to_string(r.variant) + ", strategy " +
                           r.strategy + ") is not of this batch");
  if (r.seed != evaluation::variantSeed(id.seed, r.variant))
    throw BatchOutputError("run of variant " + std::to_string(r.variant) +
                           " has another seed than this batch gives it");
  const int number = static_cast<int>(m - id.magnitudes.begin()) * id.runs + r.variant;
  if (!id.shard.holds(number))
    throw BatchOutputError("run of variant " + std::to_string(r.variant) + " is not of shard " +
                           evaluation::toString(id.shard));
  return number;
}

void sortRecords(const BatchIdentity& id, std::vector<evaluation::RunRecord>& records) {
  std::stable_sort(records.begin(), records.end(), [&](const auto& a, const auto& b) {
    const int na = variantNumber(id, a), nb = variantNumber(id, b);
    if (na != nb) return na < nb;
    return strategyIndex(id, a.strategy) < strategyIndex(id, b.strategy);
  });
}

BatchRuns readBatchRuns(const std::filesystem::path& dir, int* dropped) {
  BatchRuns runs;
  const auto batch_file = dir / "batch.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(batch_file, ec))
    throw BatchOutputError(dir.string() + ": no batch.json (not the output of asr evaluate)");
  try {
    runs.identity = parseBatchIdentity(readText(batch_file), batch_file.string());
  } catch (const std::invalid_argument& e) {
    throw BatchOutputError(e.what());
  }
  const auto jsonl = dir / "runs.jsonl";
  if (!std::filesystem::exists(jsonl, ec)) return runs;
  const std::string text = readText(jsonl);
  // Only lines ended by a newline are whole; a kill may cut the last one.
  std::map<int, std::vector<evaluation::RunRecord>> by_variant;
  std::size_t begin = 0;
  int line_number = 0, lost = 0;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    ++line_number;
    evaluation::RunRecord r;
    try {
      r = parseRunRecordLine(text.substr(begin, end - begin));
    } catch (const std::invalid_argument& e) {
      throw BatchOutputError(jsonl.string() + ":" + std::to_string(line_number) + ": " + e.what());
    }
    try {
      by_variant[variantNumber(runs.identity, r)].push_back(std::move(r));
    } catch (const BatchOutputError& e) {
      throw BatchOutputError(jsonl.string() + ":" + std::to_string(line_number) + ": " + e.what());
    }
  }
  if (begin < text.size()) ++lost;
  const std::size_t strategies = runs.identity.strategies.size();
  for (auto& [number, records] : by_variant) {
    std::set<std::string> seen;
    for (const auto& r : records) seen.insert(r.strategy);
    if (seen.size() != strategies || records.size() != strategies) {
      lost += static_cast<int>(records.size());
      continue;
    }
    runs.variants.insert(number);
    for (auto& r : records) runs.records.push_back(std::move(r));
  }
  sortRecords(runs.identity, runs.records);
  if (dropped) *dropped = lost;
  return runs;
}

BatchOutput::BatchOutput(const std::filesystem::path& dir, const BatchIdentity& id) : dir_(dir) {
  std::error_code ec;
  const bool has_batch = std::filesystem::is_regular_file(dir / "batch.json", ec);
  if (has_batch) {
    int dropped = 0;
    runs_ = readBatchRuns(dir, &dropped);
    std::string why;
    if (!runs_.identity.sameBatch(id, why) || !(runs_.identity.shard == id.shard)) {
      if (why.empty()) why = "the shards differ";
      throw BatchOutputError(dir.string() + " holds another batch (" + why +
                             "): give another --out or remove it");
    }
    if (dropped > 0) {  // rewrite without the lines of unfinished variants
      std::string text;
      for (const auto& r : runs_.records) text += runRecordLine(r);
      writeFileAtomically((dir / "runs.jsonl").string(), text);
    }
  } else {
    if (std::filesystem::exists(dir / "runs.jsonl", ec))
      throw BatchOutputError(dir.string() + " has runs.jsonl but no batch.json: give another " +
                             "--out or remove it");
    std::filesystem::create_directories(dir);
    writeFileAtomically((dir / "batch.json").string(), batchIdentityJson(id));
    runs_.identity = id;
  }
  jsonl_.open(dir / "runs.jsonl", std::ios::app | std::ios::binary);
  if (!jsonl_) throw std::runtime_error((dir / "runs.jsonl").string() + ": cannot open it");
}

void BatchOutput::append(int number, const std::vector<evaluation::RunRecord>& records) {
  std::string lines;
  for (const auto& r : records) lines += runRecordLine(r);
  jsonl_ << lines << std::flush;  // one write per variant: a kill cuts at most this variant
  if (!jsonl_) throw std::runtime_error((dir_ / "runs.jsonl").string() + ": cannot write it");
  runs_.variants.insert(number);
  runs_.records.insert(runs_.records.end(), records.begin(), records.end());
}

std::vector<std::string> BatchOutput::finish(const std::vector<FigureFormat>& formats) const {
  std::vector<evaluation::RunRecord> sorted = runs_.records;
  sortRecords(runs_.identity, sorted);
  auto paths = writeBatchResults(dir_, runs_.identity, sorted, formats);
  paths.insert(paths.begin(), {(dir_ / "batch.json").string(), (dir_ / "runs.jsonl").string()});
  return paths;
}

std::vector<std::string> writeBatchResults(const std::filesystem::path& dir,
                                           const BatchIdentity& id,
                                           const std::vector<evaluation::RunRecord>& records,
                                           const std::vector<FigureFormat>& formats) {
  const auto summary = evaluation::summarise(records, id.family, id.magnitudes, id.strategies);
  const std::string title = id.scenario_name + " constellation " +
                            std::to_string(id.constellation) + ", family " + id.family + ", " +
                            std::to_string(id.runs) + " variants per magnitude";
  std::vector<std::string> paths{(dir / "summary.json").string(), (dir / "report.md").string()};
  writeFileAtomically(paths[0], summaryJson(id, summary));
  writeFileAtomically(paths[1], reportMarkdown(id, summary));
  const auto figure = [&](const VectorCanvas& plot, const char* stem) {
    for (const std::string& p : writeFigure(plot, (dir / stem).string(), formats))
      paths.push_back(p);
  };
  figure(successRatePlot(summary, title), "success-rate");
  figure(viewsPlot(records, summary, title), "views");
  figure(scoresPlot(summary, title), "scores");
  figure(reliabilityPlot(summary, title), "reliability");
  return paths;
}

std::vector<std::string> mergeShards(const std::vector<std::filesystem::path>& dirs,
                                     const std::filesystem::path& out,
                                     const std::vector<FigureFormat>& formats) {
  if (dirs.empty()) throw BatchOutputError("no shard folders to merge");
  std::vector<BatchRuns> shards;
  for (const auto& dir : dirs) shards.push_back(readBatchRuns(dir));
  const BatchIdentity& first = shards.front().identity;
  std::set<int> indices;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const BatchIdentity& id = shards[i].identity;
    std::string why;
    if (!id.sameBatch(first, why))
      throw BatchOutputError(dirs[i].string() + " and " + dirs.front().string() +
                             " are not shards of one batch (" + why + ")");
    if (id.shard.count != first.shard.count)
      throw BatchOutputError(dirs[i].string() + " is shard " + evaluation::toString(id.shard) +
                             ", " + dirs.front().string() + " is of " +
                             std::to_string(first.shard.count) + " shards");
    if (!indices.insert(id.shard.index).second)
      throw BatchOutputError("shard " + evaluation::toString(id.shard) + " is given twice");
    const std::set<int> expected = shardVariants(id);
    if (shards[i].variants != expected)
      throw BatchOutputError(dirs[i].string() + ": shard " + evaluation::toString(id.shard) +
                             " is incomplete (" + std::to_string(shards[i].variants.size()) +
                             " of " + std::to_string(expected.size()) +
                             " variants); run its command again to finish it");
  }
  for (int k = 0; k < first.shard.count; ++k)
    if (!indices.count(k))
      throw BatchOutputError("shard " + std::to_string(k) + "/" +
                             std::to_string(first.shard.count) + " is missing");

  BatchIdentity whole = first;
  whole.shard = {};
  std::vector<evaluation::RunRecord> records;
  for (const auto& s : shards) records.insert(records.end(), s.records.begin(), s.records.end());
  sortRecords(whole, records);
  std::string lines;
  for (const auto& r : records) lines += runRecordLine(r);
  std::filesystem::create_directories(out);
  writeFileAtomically((out / "batch.json").string(), batchIdentityJson(whole));
  writeFileAtomically((out / "runs.jsonl").string(), lines);
  auto paths = writeBatchResults(out, whole, records, formats);
  paths.insert(paths.begin(), {(out / "batch.json").string(), (out / "runs.jsonl").string()});
  return paths;
}

}  // namespace asr::sim

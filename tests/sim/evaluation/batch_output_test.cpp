// The output folder of a batch: resuming after a kill, refusing another batch's folder, and
// merging shards into what one unsharded run writes.
#include "sim/evaluation/batch_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/evaluation/seeded_draws.h"
#include "sim/io/atomic_file.h"

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

BatchIdentity identity(evaluation::Shard shard = {}) {
  return BatchIdentity{"scenarios/C1.yaml",
                       "C1",
                       "0123456789abcdef",
                       1,
                       "shift",
                       {1.0, 2.0},
                       3,
                       7,
                       {"asr", "us"},
                       shard,
                       "ideal",
                       {}};
}

evaluation::RunRecord record(const BatchIdentity& id, double magnitude, int variant,
                             const std::string& strategy) {
  evaluation::RunRecord r;
  r.family = id.family;
  r.magnitude = magnitude;
  r.variant = variant;
  r.seed = evaluation::variantSeed(id.seed, variant);
  r.strategy = strategy;
  r.outcome = "all_scenes_recognized";
  r.views = 4 + variant;
  r.objects_found = r.objects_total = 4;
  r.scenes_complete = r.scenes_total = 1;
  r.sim_time_s = 50.5 + variant + magnitude;
  r.wall_time_s = 0.01;
  return r;
}

// Writes every variant of `id`'s shard into `dir`, as a batch would.
void fill(const fs::path& dir, const BatchIdentity& id) {
  BatchOutput out(dir, id);
  for (std::size_t m = 0; m < id.magnitudes.size(); ++m)
    for (int v = 0; v < id.runs; ++v) {
      const int number = static_cast<int>(m) * id.runs + v;
      if (!id.shard.holds(number)) continue;
      out.append(number,
                 {record(id, id.magnitudes[m], v, "asr"), record(id, id.magnitudes[m], v, "us")});
    }
  out.finish();
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class BatchOutputTest : public ::testing::Test {
 protected:
  fs::path root =
      fs::temp_directory_path() /
      ("asr-batch-output-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::remove_all(root); }
  void TearDown() override { fs::remove_all(root); }
};

TEST_F(BatchOutputTest, ResumesAfterAKillAndDropsTheCutOffVariant) {
  const BatchIdentity id = identity();
  {
    BatchOutput out(root, id);
    out.append(0, {record(id, 1.0, 0, "asr"), record(id, 1.0, 0, "us")});
    out.append(1, {record(id, 1.0, 1, "asr"), record(id, 1.0, 1, "us")});
  }
  // A kill in the middle of variant 2: one whole line of it and half of the next.
  {
    std::ofstream jsonl(root / "runs.jsonl", std::ios::app);
    jsonl << runRecordLine(record(id, 1.0, 2, "asr"));
    const std::string half = runRecordLine(record(id, 1.0, 2, "us"));
    jsonl << half.substr(0, half.size() / 2);
  }
  BatchOutput resumed(root, id);
  EXPECT_EQ(resumed.done(), (std::set<int>{0, 1}));
  EXPECT_EQ(resumed.records().size(), 4u);
  // The file itself no longer holds the unfinished variant.
  int dropped = -1;
  EXPECT_EQ(readBatchRuns(root, &dropped).records.size(), 4u);
  EXPECT_EQ(dropped, 0);
}

TEST_F(BatchOutputTest, RefusesAFolderOfAnotherBatchAndWritesNothing) {
  fill(root, identity());
  const std::string before = read(root / "runs.jsonl");
  BatchIdentity other = identity();
  other.seed = 8;
  EXPECT_THROW(BatchOutput(root, other), BatchOutputError);
  other = identity();
  other.magnitudes = {1.0};
  EXPECT_THROW(BatchOutput(root, other), BatchOutputError);
  EXPECT_THROW(BatchOutput(root, identity({1, 2})), BatchOutputError);
  EXPECT_EQ(read(root / "runs.jsonl"), before);
}

TEST_F(BatchOutputTest, RejectsALineOfAnotherBatch) {
  const BatchIdentity id = identity();
  { BatchOutput out(root, id); }
  auto r = record(id, 1.0, 0, "asr");
  r.seed += 1;
  std::ofstream(root / "runs.jsonl", std::ios::app) << runRecordLine(r);
  try {
    BatchOutput out(root, id);
    FAIL() << "accepted a run with another seed";
  } catch (const BatchOutputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs.jsonl:1"), std::string::npos) << e.what();
  }
}

TEST_F(BatchOutputTest, MergedShardsEqualOneUnshardedRun) {
  fill(root / "whole", identity());
  std::vector<fs::path> shards;
  for (int k : {2, 0, 3, 1}) {  // any order
    shards.push_back(root / ("shard" + std::to_string(k)));
    fill(shards.back(), identity({k, 4}));
  }
  mergeShards(shards, root / "merged");
  for (const char* f :
       {"batch.json", "runs.jsonl", "summary.json", "report.md", "success-rate.png", "views.png"})
    EXPECT_EQ(read(root / "merged" / f), read(root / "whole" / f)) << f;
}

TEST_F(BatchOutputTest, MergeRefusesWrongShardSets) {
  std::vector<fs::path> shards;
  for (int k = 0; k < 3; ++k) {
    shards.push_back(root / ("s" + std::to_string(k)));
    fill(shards.back(), identity({k, 3}));
  }
  const fs::path out = root / "merged";
  EXPECT_THROW(mergeShards({shards[0], shards[1]}, out), BatchOutputError);  // one missing
  EXPECT_THROW(mergeShards({shards[0], shards[1], shards[1]}, out), BatchOutputError);  // twice
  BatchIdentity other = identity({2, 3});
  other.seed = 99;
  fill(root / "other", other);
  EXPECT_THROW(mergeShards({shards[0], shards[1], root / "other"}, out), BatchOutputError);
  // An incomplete shard: its last variant is missing.
  const BatchIdentity id = identity({2, 3});
  {
    BatchOutput partial(root / "partial", id);
    partial.append(2, {record(id, 1.0, 2, "asr"), record(id, 1.0, 2, "us")});
  }
  EXPECT_THROW(mergeShards({shards[0], shards[1], root / "partial"}, out), BatchOutputError);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NO_THROW(mergeShards(shards, out));
}

}  // namespace
}  // namespace asr::sim

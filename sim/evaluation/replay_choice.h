#pragma once
// Which runs of a batch get a replay page (`asr evaluate --write-replays`, docs/evaluation.md):
// none, the failed ones (placed runs that did not find every object), all, or every strategy's
// run of the variants listed by number (runs.jsonl's `variant`, at every magnitude). Each goes
// to DIR/replays/m<M>-v<VVVV>-<strategy>.html.

#include <string>
#include <vector>

#include "core/evaluation/run_record.h"

namespace asr::sim {

struct ReplayChoice {
  enum class Kind { None, Failed, All, Variants };
  Kind kind = Kind::None;
  std::vector<int> variants;  // Kind::Variants: ascending, no repeats

  bool any() const { return kind != Kind::None; }
  bool wants(const evaluation::RunRecord& run) const;
};

// "none", "failed", "all" or variant numbers "3,17"; throws std::invalid_argument saying what it
// takes otherwise.
ReplayChoice parseReplayChoice(const std::string& text);

// "m1-v0003-asr.html": the variant's magnitude and number as in its scenario's name
// (variantName), then the strategy.
std::string replayFileName(double magnitude, int variant, const std::string& strategy);

}  // namespace asr::sim

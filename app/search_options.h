#pragma once
// The options `asr run` and `asr experiments` share that change a run's parameters
// (sim::SearchOverrides): --aggregation
// weighted_sum|mean_times_inverse_cost|sum_times_inverse_cost; and --paper-loop, which is
// --strategy asr-paper (kept for scripts written before the strategy registry).

#include <memory>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "core/nbv/nbv_parameters.h"
#include "sim/search_run.h"

namespace asr::app {

struct SearchOptions {
  std::string aggregation;  // empty: the default of core/nbv/nbv_parameters.h
  bool paper_loop = false;
  sim::SearchOverrides overrides() const {
    sim::SearchOverrides o;
    if (!aggregation.empty()) o.aggregation = nbv::parseAggregation(aggregation);
    return o;
  }
};

// The strategy a run uses: `strategy`, or asr-paper for --paper-loop (with asr only). Throws
// std::invalid_argument for --paper-loop with another strategy.
inline std::string strategyOf(const std::string& strategy, const SearchOptions& opt) {
  if (!opt.paper_loop) return strategy;
  if (strategy != "asr" && strategy != "asr-paper")
    throw std::invalid_argument(
        "--paper-loop is --strategy asr-paper; it cannot go with --strategy " + strategy);
  return "asr-paper";
}

// --aggregation, and --paper-loop unless `with_paper_loop` is false (experiments runs both loops).
inline void addSearchOptions(CLI::App* cmd, SearchOptions& opt, bool with_paper_loop = true) {
  if (with_paper_loop)
    cmd->add_flag("--paper-loop", opt.paper_loop,
                  "The same as --strategy asr-paper: ASR as the paper's loop, every choice of "
                  "its Sec. VI and Algorithms 1-3 (the mean reward whatever --aggregation says; "
                  "docs/asr-loop.md, \"The paper's loop\")");
  const nbv::Aggregation defaults = nbv::NbvParameters{}.aggregation;
  cmd->add_option("--aggregation", opt.aggregation,
                  std::string("NBV reward form: weighted_sum (the original system's), "
                              "mean_times_inverse_cost (the paper's mean) or "
                              "sum_times_inverse_cost (the paper's product with the original's "
                              "normalised sum); default ") +
                      nbv::toString(defaults) + " (docs/nbv.md)")
      ->check(CLI::IsMember({nbv::toString(nbv::Aggregation::WeightedSum),
                             nbv::toString(nbv::Aggregation::MeanTimesInverseCost),
                             nbv::toString(nbv::Aggregation::SumTimesInverseCost)}));
}

}  // namespace asr::app

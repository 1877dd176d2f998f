#include "sim/evaluation/replay_choice.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace asr::sim {

bool ReplayChoice::wants(const evaluation::RunRecord& run) const {
  if (!run.placed()) return false;  // no run, nothing to replay
  switch (kind) {
    case Kind::None:
      return false;
    case Kind::Failed:
      return !run.allObjectsFound();
    case Kind::All:
      return true;
    case Kind::Variants:
      return std::binary_search(variants.begin(), variants.end(), run.variant);
  }
  return false;
}

ReplayChoice parseReplayChoice(const std::string& text) {
  ReplayChoice choice;
  if (text == "none") return choice;
  if (text == "failed") return choice.kind = ReplayChoice::Kind::Failed, choice;
  if (text == "all") return choice.kind = ReplayChoice::Kind::All, choice;
  const std::string expected =
      "expected none, failed, all or variant numbers such as 0,7 (runs.jsonl's \"variant\"), got "
      "'" +
      text + "'";
  std::istringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.empty() || item.size() > 9 ||
        !std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw std::invalid_argument(expected);
    choice.variants.push_back(std::stoi(item));
  }
  if (choice.variants.empty() || text.back() == ',') throw std::invalid_argument(expected);
  std::sort(choice.variants.begin(), choice.variants.end());
  choice.variants.erase(std::unique(choice.variants.begin(), choice.variants.end()),
                        choice.variants.end());
  choice.kind = ReplayChoice::Kind::Variants;
  return choice;
}

std::string replayFileName(double magnitude, int variant, const std::string& strategy) {
  char text[48];
  std::snprintf(text, sizeof text, "m%g-v%04d-", magnitude, variant);
  return text + strategy + ".html";
}

}  // namespace asr::sim

#pragma once
// --strategy as every command reads it: the names and descriptions of the strategy registry
// (core/strategies/registry.h).

#include <stdexcept>
#include <string>
#include <vector>

#include "core/strategies/registry.h"

namespace asr::app {

// Every registered name, for CLI::IsMember.
inline std::vector<std::string> strategyNameList() {
  std::vector<std::string> names;
  for (const StrategyEntry& e : strategyRegistry()) names.emplace_back(e.name);
  return names;
}

// Every strategy on a line of its own with its description, oracles marked, for --help.
inline std::string strategyHelp() {
  std::string help;
  for (const StrategyEntry& e : strategyRegistry())
    help += std::string("\n    ") + e.name + (e.oracle ? " [oracle]" : "") + ": " + e.description;
  return help + "\n    (docs/strategies.md)";
}

// "a,b,c" -> its names, each a registered strategy given once; throws std::invalid_argument.
inline std::vector<std::string> parseStrategyList(const std::string& list) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= list.size()) {
    const std::size_t comma = std::min(list.find(',', from), list.size());
    const std::string item = list.substr(from, comma - from);
    findStrategy(item);  // throws naming every strategy
    for (const std::string& s : out)
      if (s == item) throw std::invalid_argument("'" + item + "' is given twice");
    out.push_back(item);
    from = comma + 1;
  }
  return out;
}

}  // namespace asr::app

#include "tests/regression/golden_table.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace asr::regression {
namespace {

constexpr const char* kHeader = "scenario,constellation,strategy,seed,views,found,outcome";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  return out;
}

}  // namespace

std::string goldenTablePath() {
  return std::string(ASR_SOURCE_DIR) + "/tests/regression/view_counts.csv";
}

std::vector<GoldenRow> readGoldenTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::vector<GoldenRow> rows;
  std::string line;
  bool header = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (!header) {
      if (line != kHeader) throw std::runtime_error(where + "expected the header " + kHeader);
      header = true;
      continue;
    }
    const auto f = split(line);
    if (f.size() != 7) throw std::runtime_error(where + "expected 7 fields");
    try {
      rows.push_back(
          {f[0], std::stoi(f[1]), f[2], std::stoull(f[3]), std::stoi(f[4]), std::stoi(f[5]), f[6]});
    } catch (const std::logic_error&) {
      throw std::runtime_error(where + "constellation, seed, views and found must be integers");
    }
  }
  return rows;
}

std::string formatGoldenTable(const std::vector<GoldenRow>& rows) {
  std::ostringstream out;
  out << "# View counts of the ASR loop and the uninformed search (docs/asr-loop.md, \"Regression\n"
         "# tests\"), checked exactly by CTest (regression_tests). Rewrite on purpose with\n"
         "# scripts/update-golden; add a case by adding a row (any numbers) and rewriting.\n"
      << kHeader << "\n";
  for (const auto& r : rows)
    out << r.scenario << "," << r.constellation << "," << r.strategy << "," << r.seed << ","
        << r.views << "," << r.found << "," << r.outcome << "\n";
  return out.str();
}

}  // namespace asr::regression

#pragma once
// The rows of a libism-golden file (tests/data/libism-golden/*.csv): one recognition call
// of the original library each, on a recorded set whole or with objects removed.

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace asr::bench {

struct GoldenRow {
  std::string variant;               // full, minus1 or minus2
  int set = 0;                       // recorded set index
  std::vector<std::string> removed;  // type names the original removed, in order
  double wall_ms = 0;                // the original's time for the call
};

// The call rows of `path`, skipping the parameter line, the header and the SUMMARY lines.
inline std::vector<GoldenRow> readGoldenRows(const std::string& path) {
  std::vector<GoldenRow> rows;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);  // parameters
  std::getline(in, line);  // column names
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind("SUMMARY", 0) == 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    GoldenRow row{f[0], std::stoi(f[1]), {}, std::stod(f[7])};
    std::stringstream rs(f[3]);
    for (std::string x; std::getline(rs, x, '+');) {
      if (x != "-") row.removed.push_back(x);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace asr::bench

// core/ is built in floors (docs/architecture.md): a folder includes only folders on floors
// below it, so there is no folder-level cycle. This test reads every file of core/ and checks
// each `#include "core/..."` against the floor plan; a new folder must be given a floor here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace {

// Floor of every folder of core/, bottom first. Folders on one floor may not include each
// other.
const std::map<std::string, int> kFloors{
    {"geometry", 0},   {"common", 1},   {"robot", 2},      {"world", 3},
    {"ism", 4},        {"nbv", 4},      {"episode", 5},    {"asr", 6},
    {"strategies", 7}, {"scenario", 8}, {"evaluation", 9},
};

TEST(CoreFolders, IncludeOnlyFoldersBelowThem) {
  const std::filesystem::path core = std::filesystem::path(ASR_SOURCE_DIR) / "core";
  const std::regex include(R"re(^\s*#\s*include\s*"core/([a-z_]+)/)re");
  int includes = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(core)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    const std::string folder = entry.path().lexically_relative(core).begin()->string();
    const auto floor = kFloors.find(folder);
    ASSERT_NE(floor, kFloors.end()) << "core/" << folder << " has no floor in this test";
    std::ifstream in(entry.path());
    int line_number = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_number;
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      ++includes;
      const std::string target = m[1];
      if (target == folder) continue;
      const auto to = kFloors.find(target);
      ASSERT_NE(to, kFloors.end()) << entry.path() << ":" << line_number << " includes core/"
                                   << target << ", which has no floor";
      EXPECT_LT(to->second, floor->second)
          << entry.path() << ":" << line_number << ": core/" << folder << " (floor "
          << floor->second << ") includes core/" << target << " (floor " << to->second << ")";
    }
  }
  EXPECT_GT(includes, 100);  // the files were found and read
}

}  // namespace

#pragma once
// The output folder of one run (`asr run --out`, asr_sim.run(out=...); docs/asr-loop.md,
// "Output folders"): checked before the search starts, so that a run neither mixes its files
// with an earlier run's nor finds out after the whole search that it cannot write them.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace asr::sim {

// The folder cannot take the run: bad input (exit 2).
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// ... because it holds another run's outputs (and --force was not given).
class RunFolderTaken : public RunFolderError {
 public:
  using RunFolderError::RunFolderError;
};
// ... because it cannot be created or written.
class RunFolderUnwritable : public RunFolderError {
 public:
  using RunFolderError::RunFolderError;
};

// What a run writes into its folder, files and folders (relative names), the contact sheet's
// pages (contact-sheet*.png) aside.
const std::vector<std::string>& runOutputNames();

// Makes `dir` ready for a run: creates it; when it holds any of runOutputNames() or a page of
// a contact sheet, throws
// RunFolderTaken naming the folder and the first such output, unless `force`, which removes
// them (and nothing else) first; then checks that a file can be written there (throws
// RunFolderUnwritable naming the folder otherwise).
void prepareRunFolder(const std::filesystem::path& dir, bool force);

}  // namespace asr::sim

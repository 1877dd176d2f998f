#include "sim/run/output_folder.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace asr::sim {

// contact-sheet.png: the one-page sheet of runs written before the sheet was paged.
const std::vector<std::string>& runOutputNames() {
  static const std::vector<std::string> names{
      "run.json",     "log.jsonl",         "summary.json", "overview.png", "overview.svg",
      "overview.pdf", "contact-sheet.png", "snapshots",    "nbv-problems", "replay.html"};
  return names;
}

void prepareRunFolder(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw RunFolderUnwritable(dir.string() + ": cannot create the output folder" +
                              (ec ? " (" + ec.message() + ")" : ""));
  std::vector<std::string> held;
  for (const std::string& name : runOutputNames())
    if (fs::exists(dir / name)) held.push_back(name);
  for (const auto& entry : fs::directory_iterator(dir, ec)) {  // the contact sheet's pages
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    if (name.rfind("contact-sheet", 0) == 0 && (ext == ".png" || ext == ".svg" || ext == ".pdf"))
      held.push_back(name);
  }
  for (const std::string& name : held) {
    if (!force)
      throw RunFolderTaken(dir.string() + " holds another run (" + name +
                           "): choose another --out, or --force to clear its outputs first");
    fs::remove_all(dir / name, ec);
    if (ec)
      throw RunFolderUnwritable(dir.string() + ": cannot remove " + name + " (" + ec.message() +
                                ")");
  }
  // A probe file, removed again: the folder's permissions say nothing of a read-only mount.
  const fs::path probe = dir / (".asr-write-test-" + std::to_string(::getpid()));
  bool written = false;
  {
    std::ofstream out(probe);
    written = static_cast<bool>(out << "x" << std::flush);
  }
  fs::remove(probe, ec);
  if (!written) throw RunFolderUnwritable(dir.string() + ": cannot write into the output folder");
}

}  // namespace asr::sim

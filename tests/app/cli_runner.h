#pragma once
// Runs the built `asr` executable in a shell and captures its exit code, stdout and stderr.

#include <string>

namespace asr::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CliResult runCli(const std::string& args);

// The whole content of a text file ("" when it cannot be read).
std::string readTextFile(const std::string& path);

// A fresh empty folder below the system's temporary directory.
std::string makeTempDir();

}  // namespace asr::testing

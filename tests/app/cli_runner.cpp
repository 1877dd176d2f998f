#include "tests/app/cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace asr::testing {

std::string makeTempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "asr-cli-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliResult runCli(const std::string& args) {
  const std::string dir = makeTempDir();
  const std::string cmd =
      std::string(ASR_CLI_PATH) + " " + args + " >" + dir + "/out 2>" + dir + "/err </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readTextFile(dir + "/out");
  r.err = readTextFile(dir + "/err");
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace asr::testing

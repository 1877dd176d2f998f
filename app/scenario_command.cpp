// `asr scenario from-recording REC.sqlite [--scenes P1,P2] [--types TYPES.yaml] [--set K]
// [-o SCENARIO.yaml]`: a runnable scenario from a recording of the original system
// (docs/recordings.md). Warnings (types the types file lacks) go to stderr; the file is written
// atomically, and nothing is written on bad input (exit 2) or failure (exit 1).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "sim/io/atomic_file.h"
#include "sim/recording/scenario_from_recording.h"

namespace asr::app {
namespace {

struct FromRecordingArgs {
  sim::FromRecordingOptions options;
  std::vector<std::string> scenes;
  int set = -1;
  std::vector<std::string> argv;  // as given, for the header comment
};

}  // namespace

void addScenarioCommand(CLI::App& cli, int& exit_code) {
  auto* group = cli.add_subcommand("scenario", "Make scenarios");
  group->require_subcommand(1);
  auto* cmd = group->add_subcommand("from-recording",
                                    "Write a scenario from a recording of the original ASR system");
  auto args = std::make_shared<FromRecordingArgs>();
  args->options.types_file = sim::defaultObjectTypesFile();
  cmd->add_option("recording", args->options.recording, "The original's .sqlite recording")
      ->required();
  cmd->add_option("--scenes", args->scenes, "Patterns to use (default: all)")->delimiter(',');
  cmd->add_option("--types", args->options.types_file,
                  "Object types file (top level object_types:; default assets/asr-objects.yaml)");
  cmd->add_option("--set", args->set, "Index of the recorded set of every pattern (default: last)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("-o,--output", args->options.output,
                  "Scenario file to write (default: the recording's name with .yaml, here)");
  cmd->callback([cmd, args, &exit_code] {
    sim::FromRecordingOptions o = args->options;
    if (o.output.empty()) o.output = std::filesystem::path(o.recording).stem().string() + ".yaml";
    o.scenes = args->scenes;
    if (args->set >= 0) o.set = args->set;
    o.command = "asr scenario from-recording " + o.recording;
    if (!o.scenes.empty()) {
      std::string list;
      for (const auto& s : o.scenes) list += (list.empty() ? "" : ",") + s;
      o.command += " --scenes " + list;
    }
    if (cmd->count("--types")) o.command += " --types " + o.types_file;
    if (o.set) o.command += " --set " + std::to_string(*o.set);
    o.command += " -o " + o.output;
    try {
      sim::MeshLibrary meshes;
      const sim::FromRecordingResult r = sim::scenarioFromRecording(o, meshes);
      for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
      sim::writeFileAtomically(o.output, r.yaml);
      std::cout << o.output << "\n";
    } catch (const sim::FromRecordingError& e) {
      std::cerr << e.what() << "\n";
      exit_code = kInvalidInput;
    } catch (const std::exception& e) {
      std::cerr << o.recording << ": " << e.what() << "\n";
      exit_code = kRuntimeFailure;
    }
  });
}

}  // namespace asr::app

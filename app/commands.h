#pragma once
// The subcommands of `asr`. Each registers its options on the CLI and, when chosen, runs and sets
// the process exit code: 0 success, 2 invalid input (nothing written), 1 runtime failure.

#include <CLI/CLI.hpp>

namespace asr::app {

enum ExitCode : int { kOk = 0, kRuntimeFailure = 1, kInvalidInput = 2 };

void addValidateCommand(CLI::App& cli, int& exit_code);
void addRunCommand(CLI::App& cli, int& exit_code);
void addNbvCommand(CLI::App& cli, int& exit_code);
void addIsmCommands(CLI::App& cli, int& exit_code);         // learn, recognize, predict
void addExperimentsCommand(CLI::App& cli, int& exit_code);  // the paper's Tables I-III
void addFiguresCommand(CLI::App& cli, int& exit_code);      // the paper's Figs. 4-9
void addEvaluateCommand(CLI::App& cli, int& exit_code);     // batches of seeded variants
void addScenarioCommand(CLI::App& cli, int& exit_code);     // scenario from-recording

}  // namespace asr::app

// asr: the command-line tool of asr-sim (README.md lists every subcommand and option).
#include <iostream>

#include "app/commands.h"

int main(int argc, char** argv) {
  CLI::App cli{"asr-sim: active scene recognition in simulation (Meissner et al., IROS 2016)"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "asr-sim 0.1.0");

  int exit_code = asr::app::kOk;
  asr::app::addValidateCommand(cli, exit_code);
  asr::app::addRunCommand(cli, exit_code);
  asr::app::addNbvCommand(cli, exit_code);
  asr::app::addIsmCommands(cli, exit_code);
  asr::app::addExperimentsCommand(cli, exit_code);
  asr::app::addFiguresCommand(cli, exit_code);
  asr::app::addEvaluateCommand(cli, exit_code);
  asr::app::addScenarioCommand(cli, exit_code);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);  // prints help/version or the usage error
    return code == 0 ? asr::app::kOk : asr::app::kInvalidInput;
  }
  return exit_code;
}

// `asr validate FILE...`: checks scenario files (syntax, keys, types, values, references, meshes
// and geometry) and prints one line per problem: FILE:LINE:COLUMN: KEY.PATH: MESSAGE.
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "sim/scenario_checks.h"

namespace asr::app {

void addValidateCommand(CLI::App& cli, int& exit_code) {
  auto* cmd = cli.add_subcommand("validate", "Check scenario files; exit 2 if any is invalid");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "Scenario YAML files")->required();
  cmd->callback([files, &exit_code] {
    for (const auto& file : *files) {
      try {
        sim::MeshLibrary meshes;
        const Scenario s = sim::loadCheckedScenario(file, meshes);
        std::cout << file << ": valid (scenario " << s.name << ", " << s.object_types.size()
                  << " object types, " << s.scenes.size() << " scenes, " << s.constellations.size()
                  << " constellations)\n";
      } catch (const sim::ScenarioError& e) {
        for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
        exit_code = kInvalidInput;
      } catch (const std::exception& e) {
        std::cerr << file << ": " << e.what() << "\n";
        exit_code = kRuntimeFailure;
      }
    }
  });
}

}  // namespace asr::app

#include "sim/io/scenario/scenario_loader.h"

#include "core/geometry/occupancy_grid.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {
namespace {

// Records the 1-based position of every mapping value and sequence item under its key path, so
// checks after loading (geometry, meshes) can still point at the line.
void recordSourceMap(const YAML::Node& node, const std::string& path,
                     std::map<std::string, SourceLocation>& map) {
  const YAML::Mark mark = node.Mark();
  if (mark.line >= 0) map.emplace(path, SourceLocation{mark.line + 1, mark.column + 1});
  if (node.IsMap()) {
    for (const auto& entry : node)
      if (entry.first.IsScalar())
        recordSourceMap(entry.second, childKeyPath(path, entry.first.Scalar()), map);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      recordSourceMap(node[i], indexKeyPath(path, i), map);
  }
}

// The floor map, with the clearance map and the planner's arrays beside it, is the largest
// allocation a room makes (kMaxGridCells).
void checkFloorMapSize(const asr::Scenario& s, DiagnosticSink& sink) {
  const double resolution = s.simulation.navigation.grid_resolution_m;
  if (!(resolution > 0)) return;  // SimulationParams::validate reports it
  const double cells =
      std::ceil(s.world.room_size.x() / resolution) * std::ceil(s.world.room_size.y() / resolution);
  if (cells <= kMaxGridCells) return;
  const auto at = s.source_map.find("world.room.size");
  std::ostringstream message;
  message << "the floor map would have " << cells << " cells at simulation.navigation."
          << "grid_resolution " << resolution << " m (at most 2.5e+07, about 1 GB): make the room "
          << "smaller or the cells larger";
  sink.errorAtLine(at == s.source_map.end() ? 0 : at->second.line,
                   at == s.source_map.end() ? 0 : at->second.column, "world.room.size",
                   message.str());
}

const InputKind kScenarioFile{"a scenario file", "a mapping of scenario keys"};

// The scenario of a parsed document (nothing when the file could not be parsed: the reasons are
// in the sink, which is thrown at the end).
asr::Scenario readScenario(const std::optional<YAML::Node>& document,
                           const std::string& path_for_messages, DiagnosticSink& sink) {
  if (!document) sink.throwIfAny();

  std::error_code ec;
  std::filesystem::path file = std::filesystem::absolute(path_for_messages, ec);
  if (ec) file = path_for_messages;  // e.g. an empty name: relative paths resolve against "."
  file = file.lexically_normal();
  asr::Scenario scenario;
  scenario.source_path = file.string();
  scenario.name = file.stem().string();

  YamlReader reader(sink);
  scenario_io::Context ctx{reader, file.parent_path(), std::nullopt, std::nullopt,
                           true,   std::nullopt};
  MapReader top(reader, YamlField{*document, "", document->Mark()},
                {"name", "world", "object_types", "robot", "scenes", "constellations", "parameters",
                 "simulation"});
  if (!top.valid()) sink.throwIfAny();

  scenario.name = top.string("name", scenario.name);
  // Order matters: the room bounds the positions, the types are referenced by scenes and
  // constellations, the PTU limits bound the robot starts.
  if (const auto f = top.require("world")) scenario.world = scenario_io::readWorld(ctx, *f);
  if (const auto f = top.require("object_types"))
    scenario.object_types = scenario_io::readObjectTypes(ctx, *f);
  if (const auto f = top.require("robot")) scenario.robot = scenario_io::readRobot(ctx, *f);
  if (const auto f = top.get("scenes")) scenario.scenes = scenario_io::readScenes(ctx, *f);
  if (const auto f = top.require("constellations"))
    scenario.constellations = scenario_io::readConstellations(ctx, *f, scenario.robot);
  if (const auto f = top.get("parameters"))
    scenario.parameters = scenario_io::readParameters(ctx, *f);
  if (const auto f = top.get("simulation"))
    scenario.simulation = scenario_io::readSimulation(ctx, *f);
  recordSourceMap(*document, "", scenario.source_map);
  checkFloorMapSize(scenario, sink);
  sink.throwIfAny();
  return scenario;
}

}  // namespace

asr::Scenario loadScenario(const std::string& path) {
  DiagnosticSink sink(path);
  const auto document = loadYamlDocument(path, kScenarioFile, sink);
  return readScenario(document, path, sink);
}

asr::Scenario loadScenarioFromString(const std::string& yaml_text,
                                     const std::string& path_for_messages) {
  DiagnosticSink sink(path_for_messages);
  const auto document = parseYamlDocument(yaml_text, kScenarioFile, sink);
  return readScenario(document, path_for_messages, sink);
}

}  // namespace asr::sim

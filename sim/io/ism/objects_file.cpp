#include "sim/io/ism/objects_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {

std::vector<ObjectEntry> loadObjectsFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw ScenarioError({Diagnostic{path, 0, 0, "", "cannot open the file"}});
  std::ostringstream text;
  text << in.rdbuf();

  DiagnosticSink sink(path);
  const auto document = parseYamlDocument(text.str(), sink);
  if (!document) sink.throwIfAny();
  if (document->IsNull()) {
    sink.errorAtLine(1, 1, "", "the file is empty (expected `objects: [...]`)");
    sink.throwIfAny();
  }
  YamlReader reader(sink);
  scenario_io::Context ctx{reader, std::filesystem::absolute(path).parent_path(), std::nullopt,
                           std::nullopt, true};
  MapReader top(reader, YamlField{*document, "", document->Mark()}, {"objects"});
  std::vector<ObjectEntry> out;
  if (!top.valid()) sink.throwIfAny();
  const auto list_field = top.require("objects");
  if (!list_field) sink.throwIfAny();
  const auto items = reader.list(*list_field);
  if (items) {
    for (const auto& item : *items) {
      MapReader map(reader, item, scenario_io::withPoseKeys({"type", "id"}));
      if (!map.valid()) continue;
      ObjectEntry e;
      e.line = item.mark.line + 1;
      const auto type = map.requiredString("type");
      if (const auto id = map.get("id")) {
        if (const auto s = reader.string(*id)) e.id = *s;
      }
      const auto pose = scenario_io::readPose(ctx, map, false);
      if (!type || !pose) continue;
      e.type = *type;
      e.X_WO = *pose;
      out.push_back(e);
    }
  }
  sink.throwIfAny();
  return out;
}

}  // namespace asr::sim

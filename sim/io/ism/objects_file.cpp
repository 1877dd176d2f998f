#include "sim/io/ism/objects_file.h"

#include <filesystem>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {

std::vector<ObjectEntry> loadObjectsFile(const std::string& path) {
  DiagnosticSink sink(path);
  const auto document = loadYamlDocument(path, {"an objects file", "`objects: [...]`"}, sink);
  if (!document) sink.throwIfAny();
  YamlReader reader(sink);
  scenario_io::Context ctx{reader,       std::filesystem::absolute(path).parent_path(),
                           std::nullopt, std::nullopt,
                           true,         std::nullopt};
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

#include "sim/io/scenario/object_types_file.h"

#include <filesystem>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {

std::vector<ObjectType> loadObjectTypesFile(const std::string& path) {
  DiagnosticSink sink(path);
  const auto document =
      loadYamlDocument(path, {"a types file", "a mapping with 'object_types'"}, sink);
  if (!document) sink.throwIfAny();
  YamlReader reader(sink);
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::absolute(path, ec).lexically_normal();
  scenario_io::Context ctx{reader, file.parent_path(), std::nullopt, std::nullopt,
                           true,   std::nullopt};
  MapReader top(reader, YamlField{*document, "", document->Mark()}, {"object_types"});
  std::vector<ObjectType> types;
  if (top.valid())
    if (const auto f = top.require("object_types")) types = scenario_io::readObjectTypes(ctx, *f);
  sink.throwIfAny();
  return types;
}

}  // namespace asr::sim

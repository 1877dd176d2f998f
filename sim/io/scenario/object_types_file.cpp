#include "sim/io/scenario/object_types_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {

std::vector<ObjectType> loadObjectTypesFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError({Diagnostic{path, 0, 0, "", "is a directory, not a types file"}});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({Diagnostic{path, 0, 0, "", "cannot open the file"}});
  std::ostringstream text;
  text << in.rdbuf();

  DiagnosticSink sink(path);
  const auto document = parseYamlDocument(text.str(), sink);
  if (!document) sink.throwIfAny();
  if (document->IsNull()) {
    sink.errorAtLine(1, 1, "", "the file is empty (expected a mapping with 'object_types')");
    sink.throwIfAny();
  }
  YamlReader reader(sink);
  const std::filesystem::path file = std::filesystem::absolute(path, ec).lexically_normal();
  scenario_io::Context ctx{reader, file.parent_path(), std::nullopt, std::nullopt, true};
  MapReader top(reader, YamlField{*document, "", document->Mark()}, {"object_types"});
  std::vector<ObjectType> types;
  if (top.valid())
    if (const auto f = top.require("object_types")) types = scenario_io::readObjectTypes(ctx, *f);
  sink.throwIfAny();
  return types;
}

}  // namespace asr::sim

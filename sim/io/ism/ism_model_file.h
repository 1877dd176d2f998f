#pragma once
// Our own scene model file (docs/scene-models.md, "Model file"): the trees of ISMs of a
// SceneModelSet as YAML, format key `asr-sim/scene-models/1`. Doubles are written with 17
// significant digits, so writing and reading back gives the same bits.

#include <stdexcept>
#include <string>

#include "core/ism/ism_model.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {

// A model file that cannot be read, is not valid YAML (syntax errors, duplicate keys), or holds
// invalid entries: every problem found as a Diagnostic, what() one per line as
// "FILE:LINE:COLUMN: KEY.PATH: MESSAGE" (the position left out when there is none).
class ModelFileError : public ScenarioError {
 public:
  using ScenarioError::ScenarioError;
};

// The YAML text of `models`. Votes are written member by member in vote order; tree structure
// (parent, children, heights) is implied by the child members. Throws std::invalid_argument for
// a model whose ids or indices are out of range.
std::string sceneModelsToYaml(const ism::SceneModelSet& models);

// Writes sceneModelsToYaml(models) to `path` atomically (writeFileAtomically).
void writeSceneModels(const ism::SceneModelSet& models, const std::string& path);

// Reads a file written by writeSceneModels, opened and parsed as every YAML input file is
// (sim/io/yaml/yaml_document.h); every problem is reported, not only the first. Name tables keep
// their order; each tree keeps its ISM order and root; members are contiguous in vote order;
// parent, children (in member order), heights and max_height are rebuilt and checked to form one
// tree per scene. Throws ModelFileError.
ism::SceneModelSet readSceneModels(const std::string& path);

// As readSceneModels, from YAML text; messages name `path_for_messages`.
ism::SceneModelSet sceneModelsFromYaml(const std::string& yaml_text,
                                       const std::string& path_for_messages);

}  // namespace asr::sim

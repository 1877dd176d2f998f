#pragma once
// asr_sim.SceneModels: a learnt model set shared by every Python object that uses it.

#include <memory>

#include "core/ism/ism_model.h"

namespace asr::python {

struct ModelsHandle {
  std::shared_ptr<const ism::SceneModelSet> models;
};

}  // namespace asr::python

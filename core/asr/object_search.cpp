#include "core/asr/object_search.h"

#include <stdexcept>
#include <utility>

namespace asr {

void ObjectSearch::start(nbv::PredictedPoses cloud) {
  cloud_ = std::move(cloud);
  view_.reset();
  view_types_.clear();
  retire_at_nbv_ = false;
}

void ObjectSearch::chooseView(std::shared_ptr<const nbv::NbvResult> nbv,
                              std::vector<TypeId> types) {
  view_ = std::move(nbv);
  view_types_ = std::move(types);
}

const nbv::NbvResult& ObjectSearch::view() const {
  if (!view_) throw std::logic_error("OBJECT_SEARCH has no next best view yet");
  return *view_;
}

bool ObjectSearch::takeRetireAtNbv() {
  const bool at_nbv = retire_at_nbv_;
  retire_at_nbv_ = false;
  return at_nbv;
}

}  // namespace asr

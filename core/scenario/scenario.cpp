#include "core/scenario/scenario.h"

namespace asr {

const ObjectType* Scenario::findType(const std::string& type_name) const {
  for (const auto& t : object_types)
    if (t.name == type_name) return &t;
  return nullptr;
}

const Constellation* Scenario::findConstellation(int number) const {
  for (const auto& c : constellations)
    if (c.number == number) return &c;
  return nullptr;
}

}  // namespace asr

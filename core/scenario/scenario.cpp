#include "core/scenario/scenario.h"

#include <stdexcept>

namespace asr {

const char* toString(OverviewFraming framing) {
  return framing == OverviewFraming::Step ? "step" : "room";
}

OverviewFraming parseOverviewFraming(const std::string& name) {
  if (name == "step") return OverviewFraming::Step;
  if (name == "room") return OverviewFraming::Room;
  throw std::invalid_argument("unknown framing '" + name + "' (expected step or room)");
}

ParameterErrors RenderParams::validate() const {
  ParameterCheck c;
  c.positiveCount("width", width);
  c.positiveCount("height", height);
  c.positiveCount("camera_width", camera_width);
  // 4096 x 4096 with 4x multisampling takes about 0.5 GB of OSMesa buffers.
  for (const auto& [key, pixels] :
       {std::pair{"width", width}, {"height", height}, {"camera_width", camera_width}})
    c.atMost(key, pixels, 4096, "pixels per side of a picture");
  if (overview_eye && !overview_eye->allFinite()) c.fail("overview_eye", "must be finite");
  if (overview_target && !overview_target->allFinite()) c.fail("overview_target", "must be finite");
  if (overview_eye && overview_target && *overview_eye == *overview_target)
    c.fail("overview_target", "must differ from overview_eye");
  c.degreesInRange("overview_fovy", overview_fovy, 0, 180, true, true);
  return std::move(c).errors();
}

const ObjectType* Scenario::findType(const std::string& type_name) const {
  for (const auto& t : object_types)
    if (t.name == type_name) return &t;
  return nullptr;
}

AsrParameters asrParametersOf(const Scenario& s) {
  return AsrParameters(s.parameters.state_machine, s.parameters.recognition, s.parameters.nbv,
                       s.robot);
}

const Constellation* Scenario::findConstellation(int number) const {
  for (const auto& c : constellations)
    if (c.number == number) return &c;
  return nullptr;
}

}  // namespace asr

#pragma once
// bindEpisodeReads (episode_types.h): the properties of an episode, shared by asr_sim.Episode and
// the view a strategy gets.

#include <pybind11/stl.h>

namespace asr::python {

template <class Class, class Get>
void bindEpisodeReads(Class& cls, Get get) {
  using T = typename Class::type;
  cls.def_property_readonly(
         "configuration", [get](T& e) { return get(e).configuration(); },
         "The robot's configuration now (x, y, heading, pan, tilt; m and rad)")
      .def_property_readonly(
          "time", [get](T& e) { return get(e).time(); }, "Simulated seconds since the start")
      .def_property_readonly(
          "views", [get](T& e) { return get(e).views(); }, "Looks whose detection ran")
      .def_property_readonly(
          "distance", [get](T& e) { return get(e).distance(); }, "Metres driven by the base")
      .def_property_readonly(
          "max_views", [get](T& e) { return get(e).budget().max_views; }, "The budget's views")
      .def_property_readonly(
          "time_limit", [get](T& e) { return get(e).budget().time_limit_s; },
          "The budget's simulated seconds")
      .def_property_readonly(
          "ended", [get](T& e) { return get(e).ended(); },
          "Whether it ended (a stop, or the budget)")
      .def_property_readonly(
          "outcome",
          [get](T& e) -> std::optional<std::string> {
            const auto o = get(e).outcome();
            if (!o) return std::nullopt;
            return std::string(outcomeName(*o));
          },
          "Why it ended (run.json's outcome names), None while it runs")
      .def_property_readonly(
          "types",
          [get](T& e) {
            const IdentityCatalogue& c = get(e).catalogue();
            std::vector<std::string> names;
            for (int i = 0; i < c.typeCount(); ++i) names.push_back(c.typeName(TypeId{i}));
            return names;
          },
          "The object types a look can detect, by name")
      .def_property_readonly(
          "looks",
          [get](T& e) {
            std::vector<PyLookResult> out;
            for (const LookResult& l : get(e).looks())
              out.push_back(toPython(l, get(e).catalogue()));
            return out;
          },
          "Every look so far, oldest first")
      .def_property_readonly(
          "last_look",
          [get](T& e) -> std::optional<PyLookResult> {
            const LookResult* l = get(e).lastLook();
            if (l == nullptr) return std::nullopt;
            return toPython(*l, get(e).catalogue());
          },
          "The last look, None before the first")
      .def_property_readonly(
          "world_model",
          [get](T& e) {
            std::vector<PyDetection> out;
            for (const ObjectEstimate& o : get(e).worldModel())
              out.push_back(toPython(o.estimate, get(e).catalogue()));
            return out;
          },
          "Every object detected so far, repeated detections merged")
      .def_property_readonly(
          "answer",
          [get](T& e) -> std::optional<PyAnswer> {
            const auto& a = get(e).answer();
            if (!a) return std::nullopt;
            return toPython(*a, get(e).catalogue());
          },
          "The answer it ended with, None before");
}

}  // namespace asr::python

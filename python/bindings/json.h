#pragma once
// JSON documents (run.json, runs.jsonl lines, asr nbv --json) as Python dicts and lists: the
// module hands over exactly what the CLI writes.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace asr::python {

pybind11::object jsonToPython(const nlohmann::ordered_json& j);

}  // namespace asr::python

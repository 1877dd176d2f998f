// asr_sim.NbvProblem and estimate_nbv (docs/python.md, "Next-best views"; docs/nbv.md).
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "core/nbv/nbv_estimator.h"
#include "core/nbv/random_problem.h"
#include "python/bindings/bindings.h"
#include "python/bindings/json.h"
#include "sim/io/nbv/nbv_problem_file.h"
#include "sim/io/nbv/nbv_result_json.h"

namespace asr::python {
namespace {

struct ProblemHandle {
  nbv::NbvProblem problem;
};

py::dict estimate(const ProblemHandle& h, bool exhaustive, int threads) {
  if (threads < 1 || threads > 256) throw py::value_error("threads must be within [1, 256]");
  nbv::NbvProblem pb = h.problem;
  pb.params.threads = threads;
  std::string json;
  {
    py::gil_scoped_release release;
    // The view index depends on the sensor set-up alone; --exhaustive rates the lattice at the
    // hierarchical search's final radius, as `asr nbv --exhaustive` does.
    const nbv::ViewIndex index(pb.params);
    nbv::NbvResult result;
    if (exhaustive) {
      const nbv::NbvResult h = nbv::estimateNbv(pb, index);
      const double radius = h.steps.empty() ? pb.params.hex_radius : h.steps.back().hex_radius;
      result = nbv::exhaustiveNbv(pb, radius, index);
    } else {
      result = nbv::estimateNbv(pb, index);
    }
    json = sim::nbvResultJson(pb, result, std::nullopt);
  }
  return jsonToPython(nlohmann::ordered_json::parse(json));
}

}  // namespace

void bindNbv(py::module_& m) {
  py::class_<ProblemHandle>(m, "NbvProblem",
                            "One next-best-view problem: predicted poses, the robot's state, the "
                            "map and the NBV parameters (docs/nbv.md, problem files)")
      .def(
          "save",
          [](const ProblemHandle& h, const std::string& path) {
            sim::saveNbvProblem(h.problem, path);
          },
          py::arg("path"), "Writes it as a problem file `asr nbv` reads")
      .def_property_readonly("predicted_poses", [](const ProblemHandle& h) {
        return static_cast<int>(h.problem.poses.size());
      });
  m.def(
      "load_nbv_problem",
      [](const std::string& path) { return ProblemHandle{sim::loadNbvProblem(path)}; },
      py::arg("path"),
      "Reads a problem file (asr run --nbv-problems writes one per estimate); ValueError "
      "naming file, line and key on bad input");
  m.def(
      "generate_nbv_problem",
      [](std::uint64_t seed) { return ProblemHandle{nbv::randomProblem(nbv::c2LikeSpec(), seed)}; },
      py::arg("seed") = 1, "A reproducible C2-like problem (`asr nbv --generate c2-like`)");
  m.def("estimate_nbv", &estimate, py::arg("problem"), py::arg("exhaustive") = false,
        py::arg("threads") = 1,
        "The next-best view of `problem` (paper Sec. VI-C), as `asr nbv --json` prints it: a dict "
        "with found, the view, its rating and every refinement step");
}

}  // namespace asr::python

// The extension module asr_sim._asr_sim; the package asr_sim (python/asr_sim/) re-exports it
// with the parts written in Python (docs/python.md).
#include <pybind11/numpy.h>

#include "python/bindings/bindings.h"

PYBIND11_MODULE(_asr_sim, m) {
  using namespace asr::python;
  namespace py = pybind11;
  m.doc() =
      "asr-sim: Active Scene Recognition in simulation (the C++ core; use the asr_sim package)";
  // pybind11 looks numpy's C API up once, in a function-local static that imports numpy: first
  // done by a strategy on a batch thread, it waits for the GIL while holding the static's guard,
  // and a second thread holding the GIL waits for the guard. Done here, on import, it is done
  // once with the GIL held. Without numpy the module still imports; array results then raise
  // ImportError when asked for.
  try {
    py::module_::import("numpy");
    py::array_t<double> warm(0);
  } catch (const py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
  }
  bindErrors(m);
  // Classes before the functions that return them, so that signatures name them.
  bindModels(m);
  bindScenarios(m);
  bindNbv(m);
  bindEpisodeValues(m);
  bindStrategies(m);
  bindEpisodes(m);
  bindRuns(m);
}

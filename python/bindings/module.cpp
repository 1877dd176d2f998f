// The extension module asr_sim._asr_sim; the package asr_sim (python/asr_sim/) re-exports it
// with the parts written in Python (docs/python.md).
#include "python/bindings/bindings.h"

PYBIND11_MODULE(_asr_sim, m) {
  using namespace asr::python;
  m.doc() = "asr-sim: Active Scene Recognition in simulation (the C++ core; use the asr_sim package)";
  bindErrors(m);
  bindScenarios(m);
  bindModels(m);
  bindNbv(m);
  bindEpisodes(m);
  bindStrategies(m);
  bindRuns(m);
}

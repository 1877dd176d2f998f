#pragma once
// Shared pieces of the asr_sim extension (docs/python.md): the module's parts, the conversions of
// poses to numpy, and running long C++ work with the GIL released while Ctrl-C stays live.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "core/geometry/pose.h"
#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"

namespace asr::python {

namespace py = pybind11;

// ---- the module's parts, one file each ----
void bindErrors(py::module_& m);
void bindScenarios(py::module_& m);
void bindModels(py::module_& m);
void bindNbv(py::module_& m);
void bindEpisodeValues(py::module_& m);  // Configuration, Detection, Answer, LookResult, ...
void bindEpisodes(py::module_& m);       // Episode
void bindStrategies(py::module_& m);
void bindRuns(py::module_& m);  // run, evaluate, read_image

// A scenario loaded and checked as `asr validate` checks it, with its meshes and (once asked
// for) its learnt scene models. A variant also keeps what writing its file needs.
struct ScenarioHandle {
  Scenario scenario;
  std::shared_ptr<sim::MeshLibrary> meshes = std::make_shared<sim::MeshLibrary>();
  // The scene models learnt from it (learnScenarioSceneModels), made on first use.
  std::shared_ptr<const ism::SceneModelSet> models();

  // Variants only: the scenario it varies, its constellation's text and its seed.
  std::shared_ptr<ScenarioHandle> base;
  std::string constellation_yaml;
  std::uint64_t variant_seed = 0;

 private:
  std::mutex mutex_;
  std::shared_ptr<const ism::SceneModelSet> models_;
};
using ScenarioPtr = std::shared_ptr<ScenarioHandle>;

// ---- poses ----
// A position as a float64 array of shape (3,) and a unit quaternion (w, x, y, z) of shape (4,).
py::array_t<double> positionArray(const Pose3& X);
py::array_t<double> quaternionArray(const Pose3& X);
// A pose from a position (3 finite numbers) and a quaternion (w, x, y, z; normalised, finite,
// not zero). Throws ValueError naming `what` for a wrong shape, NaN or a zero quaternion.
Pose3 poseFrom(const py::handle& position, const py::handle& quaternion, const std::string& what);
// A finite number; ValueError naming `what` otherwise.
double finite(double value, const std::string& what);

// ---- long work ----
// Thrown inside C++ work (by checkInterrupt) when Ctrl-C arrived: ends it at a safe point.
struct Interrupted {};

// Runs `work` on a thread of its own with the GIL released, while this thread waits and looks
// for signals every 20 ms (Python handles signals on its main thread only). When Ctrl-C
// arrives, `stop` is set: the work sees it through checkInterrupt() (or its own test) and ends at
// its next safe point; then the KeyboardInterrupt (or whatever the signal handler raised) is
// raised here. Exceptions of `work` are rethrown here, Python ones with their traceback.
void runReleased(const std::function<void()>& work);
// Throws Interrupted when Ctrl-C arrived during the runReleased call this thread serves.
void checkInterrupt();
// Whether Ctrl-C arrived during the runReleased call this thread serves.
bool interruptRequested();

}  // namespace asr::python

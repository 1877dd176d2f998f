#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <thread>

#include "python/bindings/bindings.h"
#include "sim/evaluation/batch_output.h"
#include "sim/evaluation/batch_run.h"
#include "sim/io/ism/ism_sqlite.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/io/yaml/diagnostic.h"
#include "sim/run/output_folder.h"

namespace asr::python {
namespace {

std::atomic<bool> g_interrupt{false};

// "FILE:LINE:COLUMN: KEY: message" lines, as `asr validate` prints them.
std::string diagnosticsText(const sim::ScenarioError& e) {
  std::string text;
  for (const auto& d : e.diagnostics()) text += (text.empty() ? "" : "\n") + d.str();
  return text;
}

}  // namespace

void bindErrors(py::module_& m) {
  (void)m;
  // Bad input of every kind is a ValueError whose message is the CLI's.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sim::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, diagnosticsText(e).c_str());
    } catch (const sim::RecordingError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const sim::RunFolderTaken& e) {
      PyErr_SetString(PyExc_FileExistsError, e.what());
    } catch (const sim::RunFolderUnwritable& e) {
      PyErr_SetString(PyExc_PermissionError, e.what());
    } catch (const sim::BatchOutputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

std::shared_ptr<const ism::SceneModelSet> ScenarioHandle::models() {
  const std::lock_guard lock(mutex_);
  if (!models_)
    models_ = std::make_shared<const ism::SceneModelSet>(sim::learnScenarioSceneModels(scenario));
  return models_;
}

py::array_t<double> positionArray(const Pose3& X) {
  py::array_t<double> a(3);
  auto v = a.mutable_unchecked<1>();
  for (int i = 0; i < 3; ++i) v(i) = X.translation()[i];
  return a;
}

py::array_t<double> quaternionArray(const Pose3& X) {
  const Eigen::Quaterniond q(X.rotation());
  py::array_t<double> a(4);
  auto v = a.mutable_unchecked<1>();
  v(0) = q.w(), v(1) = q.x(), v(2) = q.y(), v(3) = q.z();
  return a;
}

double finite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw py::value_error(what + " must be finite, got " + std::to_string(value));
  return value;
}

namespace {

std::vector<double> numbers(const py::handle& h, std::size_t n, const std::string& what) {
  std::vector<double> out;
  try {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n) throw py::cast_error();
    for (std::size_t i = 0; i < n; ++i) out.push_back(finite(a.at(i), what));
  } catch (const py::cast_error&) {
    throw py::value_error(what + " must be " + std::to_string(n) + " numbers");
  } catch (const py::error_already_set&) {
    throw py::value_error(what + " must be " + std::to_string(n) + " numbers");
  }
  return out;
}

}  // namespace

Pose3 poseFrom(const py::handle& position, const py::handle& quaternion, const std::string& what) {
  const auto p = numbers(position, 3, what + " position");
  const auto q = numbers(quaternion, 4, what + " quaternion (w, x, y, z)");
  const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
  if (rotation.norm() < 1e-9) throw py::value_error(what + " quaternion (w, x, y, z) is zero");
  return makePose({p[0], p[1], p[2]}, rotation.normalized());
}

void runReleased(const std::function<void()>& work) {
  g_interrupt = false;
  std::exception_ptr failure;
  std::optional<py::error_already_set> signal;  // what the signal handler raised
  {
    py::gil_scoped_release release;
    std::atomic<bool> finished{false};
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
      finished = true;
    });
    while (!finished) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (signal || finished) continue;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        signal.emplace();  // fetches and clears the Python error
        g_interrupt = true;
      }
    }
    worker.join();
  }
  // The signal's exception wins: the work ended because of it.
  if (signal) throw std::move(*signal);
  if (failure) std::rethrow_exception(failure);
}

void checkInterrupt() {
  if (g_interrupt) throw Interrupted{};
}

bool interruptRequested() { return g_interrupt; }

}  // namespace asr::python

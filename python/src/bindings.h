#pragma once

// The pieces of the `semloc` Python module, one function per group of classes. Each Bind*
// adds its classes and functions to the module; module.cpp calls them in order.

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>

#include "harness/scene_file.h"
#include "sim/simulator.h"

namespace semloc::python {

namespace py = pybind11;

// A loaded scene file (semloc.Scene): shared by the simulators and detectors made from it.
struct SceneHandle {
  std::filesystem::path path;
  std::shared_ptr<const harness::SceneFile> file;
};

// A live simulator of one scene (semloc.Simulator). Owns a GL context; one per thread.
struct SimulatorHandle {
  SceneHandle scene;
  std::unique_ptr<sim::Simulator> simulator;
  double last_render_ms = 0.0;  // the C++ render of the last render() call, wall time.
};

// The scene's panorama camera with the Python keywords' overrides (None keeps the scene's).
// Throws InputError naming the keyword for a size <= 0 or an unknown model.
PanoramaCamera CameraWith(const scenes::SceneDescription& scene, const py::object& width,
                          const py::object& height, const py::object& model);

void BindScene(py::module_& m);    // Scene, Simulator.
void BindDataset(py::module_& m);  // Dataset.
void BindLoop(py::module_& m);     // SoftDetector, ParticleFilter, cli.

}  // namespace semloc::python

// The `semloc` Python module's compiled part (_semloc); python/semloc/__init__.py adds run()
// and iteration on top. docs/python.md describes the module.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/error.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

PYBIND11_MODULE(_semloc, m) {
  namespace py = pybind11;
  m.doc() = "semloc: simulated scenes, datasets, detectors and localizers as numpy data.";
  // Bad input raises semloc.InputError (a ValueError) with the message the command line prints.
  py::register_exception<semloc::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("SCAN_COLUMNS") = py::tuple(py::cast(semloc::python::kScanColumns));
  m.attr("__version__") = SEMLOC_VERSION;
  semloc::python::BindScene(m);
  semloc::python::BindDataset(m);
  semloc::python::BindLoop(m);
}

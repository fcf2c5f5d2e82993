#pragma once

// Conversions between semloc's value types and Python objects for the `semloc` module. Images
// become numpy arrays without copying their pixels where the memory allows it (a moved image
// stays alive as the array's base); everything small becomes plain Python data.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/annotations.h"
#include "core/camera_annotations.h"
#include "core/frame.h"
#include "core/image.h"
#include "core/laser_scan.h"
#include "core/object_map.h"
#include "core/odometry.h"
#include "core/pose2.h"

namespace semloc::python {

namespace py = pybind11;

// The columns of a laser scan array (ScanToArray), in order.
inline const std::vector<std::string> kScanColumns = {
    "x", "y", "z", "range", "true_range", "time", "status", "instance_id", "class_id"};

// Moves `image` into a numpy array of shape (height, width) for one channel, else (height,
// width, channels), C order. No pixel is copied: the array's base owns the image.
template <typename T>
py::array ImageToArray(Image<T>&& image) {
  auto* owned = new Image<T>(std::move(image));
  py::capsule base(owned, [](void* p) { delete static_cast<Image<T>*>(p); });
  std::vector<py::ssize_t> shape = {owned->height, owned->width};
  if (owned->channels != 1) shape.push_back(owned->channels);
  return py::array_t<T>(shape, owned->data.data(), base);
}

// Copies a C-contiguous (height, width[, channels]) array into an Image. Throws InputError
// naming `name` if the array has another number of dimensions or channels.
template <typename T>
Image<T> ArrayToImage(const py::array_t<T, py::array::c_style | py::array::forcecast>& array,
                      int channels, const std::string& name);

// (x, y, yaw_deg) from a pose, and back; PoseFromPython throws InputError naming `name` unless
// given three finite numbers.
py::tuple PoseToPython(const Pose2& pose);
Pose2 PoseFromPython(const py::handle& pose, const std::string& name);

// Python data from JSON text (json.loads), for the dicts whose keys the files already define.
py::object JsonToPython(const std::string& json_text);

// The annotations as the dataset's per-frame JSON files spell them (docs/formats.md).
py::object AnnotationsToPython(const FrameAnnotations& annotations);
py::object CameraAnnotationsToPython(const CameraAnnotations& annotations);

// The landmarks of a map as map.json spells them: dicts of id, class, x, y, z, yaw_deg.
py::list LandmarksToPython(const ObjectMap& map);

// A scan as a float32 array of shape (height * width, 9), row-major beams, kScanColumns.
py::array ScanToArray(const LaserScan& scan);

// Odometry readings as a float64 array of shape (N, 3): timestamp (s), v (m/s), w (rad/s); and
// back, throwing InputError naming `name` unless the array has shape (N, 3).
py::array OdometryToArray(const std::vector<OdometrySample>& readings);
std::vector<OdometrySample> OdometryFromArray(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& array,
    const std::string& name);

// A frame (live or recorded) as a dict: index, timestamp, pose, teleported, odometry, the
// panorama's rgb / range / class / instance (when it has one), annotations, scans (folder name
// -> {"points", "width", "height"}) and camera (the perspective frame, when present). Moves the
// images out of `frame`.
py::dict FrameToPython(Frame&& frame, const std::vector<std::string>& scan_names);

}  // namespace semloc::python

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>

#include "core/angles.h"
#include "core/dataset.h"
#include "core/text_file.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace semloc::python {

namespace {

// A recorded semloc-dataset/1 folder (semloc.Dataset).
struct DatasetHandle {
  std::shared_ptr<const DatasetReader> reader;
  std::vector<std::string> scan_names;  // the lasers' folders, in the frames' scan order.
};

py::array GroundTruthToArray(const std::vector<StampedPose>& poses) {
  py::array_t<double> array({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}});
  auto out = array.mutable_unchecked<2>();
  for (size_t i = 0; i < poses.size(); ++i) {
    out(i, 0) = poses[i].timestamp;
    out(i, 1) = poses[i].T_world_robot.x;
    out(i, 2) = poses[i].T_world_robot.y;
    out(i, 3) = RadToDeg(poses[i].T_world_robot.yaw);
  }
  return array;
}

py::dict ReadFrame(const DatasetHandle& d, py::ssize_t index) {
  const py::ssize_t n = d.reader->num_frames();
  if (index < 0) index += n;
  if (index < 0 || index >= n) {
    throw py::index_error("semloc.Dataset: frame " + std::to_string(index) + " of " +
                          d.reader->dir().string() + ", which has " + std::to_string(n) +
                          " frames");
  }
  Frame frame;
  {
    py::gil_scoped_release release;
    frame = d.reader->ReadFrame(static_cast<int>(index));
  }
  return FrameToPython(std::move(frame), d.scan_names);
}

}  // namespace

void BindDataset(py::module_& m) {
  py::class_<DatasetHandle>(m, "Dataset",
                            "A recorded semloc-dataset/1 folder: len(), indexing (negative "
                            "from the end) and iteration give one frame dict each.")
      .def(py::init([](const std::filesystem::path& dir) {
             py::gil_scoped_release release;
             auto reader = std::make_shared<const DatasetReader>(dir);
             std::vector<std::string> names;
             for (const DatasetLaser& laser : reader->meta().lasers) names.push_back(laser.folder);
             return DatasetHandle{std::move(reader), std::move(names)};
           }),
           py::arg("path"),
           "Opens the folder; checks meta.json, map.json, groundtruth.txt, odometry.txt and that "
           "every frame file exists. Raises semloc.InputError naming the file otherwise.")
      .def("__len__", [](const DatasetHandle& d) { return d.reader->num_frames(); })
      .def("__getitem__", &ReadFrame, py::arg("index"),
           "Frame INDEX: index, timestamp, pose (x, y, yaw_deg), odometry (N x 3: timestamp, v, "
           "w since the previous frame), rgb, range, class, instance, annotations, scans "
           "(folder -> points N x 9 float32 with semloc.SCAN_COLUMNS, width, height) and camera "
           "when recorded.")
      .def_property_readonly(
          "meta",
          [](const DatasetHandle& d) {
            return JsonToPython(ReadTextFile(d.reader->dir() / "meta.json"));
          },
          "meta.json as a dict.")
      .def_property_readonly(
          "landmarks",
          [](const DatasetHandle& d) { return LandmarksToPython(d.reader->object_map()); })
      .def_property_readonly(
          "classes", [](const DatasetHandle& d) { return d.reader->object_map().class_names; })
      .def_property_readonly(
          "ground_truth",
          [](const DatasetHandle& d) { return GroundTruthToArray(d.reader->ground_truth()); },
          "Every frame's pose: N x 4 (timestamp, x, y, yaw_deg).")
      .def_property_readonly(
          "odometry", [](const DatasetHandle& d) { return OdometryToArray(d.reader->odometry()); },
          "Every odometry reading: M x 3 (timestamp, v, w).")
      .def_property_readonly("path", [](const DatasetHandle& d) { return d.reader->dir(); })
      .def_property_readonly("scene_file",
                             [](const DatasetHandle& d) { return d.reader->scene_file(); })
      .def("__repr__", [](const DatasetHandle& d) {
        return "<semloc.Dataset " + d.reader->dir().string() + ", " +
               std::to_string(d.reader->num_frames()) + " frames>";
      });
}

}  // namespace semloc::python

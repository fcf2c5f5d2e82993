#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>

#include "core/angles.h"
#include "core/error.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace semloc::python {

namespace {

int PositiveInt(const py::object& value, const std::string& name) {
  long long n = 0;
  const bool is_int = py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value);
  if (is_int) n = value.cast<long long>();
  if (!is_int || n <= 0 || n > 1 << 16) {
    throw InputError(Problem{.key = name,
                             .value = py::str(value).cast<std::string>(),
                             .expected = "expected a whole number of pixels in [1, 65536]"});
  }
  return static_cast<int>(n);
}

py::dict CameraToPython(const PanoramaCamera& camera) {
  py::dict d;
  d["width"] = camera.width;
  d["height"] = camera.height;
  d["model"] = ToString(camera.model);
  d["min_elevation_deg"] = RadToDeg(camera.min_elevation);
  d["max_elevation_deg"] = RadToDeg(camera.max_elevation);
  return d;
}

py::list TrajectoryToPython(const scenes::SceneDescription& scene) {
  py::list poses;
  for (const Pose2& pose : scene.TrajectoryFramePoses()) poses.append(PoseToPython(pose));
  return poses;
}

py::dict RenderToPython(sim::RenderedFrame&& frame) {
  py::dict d;
  d["rgb"] = ImageToArray(std::move(frame.panorama.rgb));
  d["range"] = ImageToArray(std::move(frame.panorama.range));
  d["class"] = ImageToArray(std::move(frame.panorama.class_id));
  d["instance"] = ImageToArray(std::move(frame.panorama.instance_id));
  d["annotations"] = AnnotationsToPython(frame.annotations);
  return d;
}

}  // namespace

PanoramaCamera CameraWith(const scenes::SceneDescription& scene, const py::object& width,
                          const py::object& height, const py::object& model) {
  PanoramaCamera camera = scene.sensors.panorama;
  if (!width.is_none()) camera.width = PositiveInt(width, "width");
  if (!height.is_none()) camera.height = PositiveInt(height, "height");
  if (!model.is_none()) camera.model = ParsePanoramaModel(py::str(model), "model");
  ThrowIfInvalid(camera.Validate());
  return camera;
}

void BindScene(py::module_& m) {
  py::class_<SceneHandle>(m, "Scene",
                          "A semloc-scene/1 file, loaded and checked (meshes and settings).")
      .def_static(
          "load",
          [](const std::filesystem::path& path, const std::vector<std::string>& overrides) {
            py::gil_scoped_release release;
            return SceneHandle{path, std::make_shared<const harness::SceneFile>(
                                         harness::LoadSceneFile(path, overrides))};
          },
          py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
          "Loads PATH with 'dotted.key=VALUE' overrides (as `semloc run --set`). Raises "
          "semloc.InputError listing every problem of the file.")
      .def_property_readonly("path", [](const SceneHandle& s) { return s.path; })
      .def_property_readonly("name", [](const SceneHandle& s) { return s.file->scene.name; })
      .def_property_readonly(
          "classes",
          [](const SceneHandle& s) {
            std::vector<std::string> names;
            for (const auto& c : s.file->scene.classes) names.push_back(c.name);
            return names;
          },
          "Landmark class names; class id k is classes[k - 1].")
      .def_property_readonly(
          "landmarks",
          [](const SceneHandle& s) { return LandmarksToPython(s.file->scene.MakeObjectMap()); },
          "The map's landmarks as placed by the file (clutter is added when a Simulator settles "
          "it): dicts of id, class, x, y, z (metres, world frame) and yaw_deg, as map.json.")
      .def_property_readonly(
          "trajectory", [](const SceneHandle& s) { return TrajectoryToPython(s.file->scene); },
          "The trajectory's frame poses, (x, y, yaw_deg) each; [] without a trajectory.")
      .def_property_readonly(
          "start", [](const SceneHandle& s) { return PoseToPython(s.file->scene.StartPose()); })
      .def_property_readonly(
          "camera",
          [](const SceneHandle& s) { return CameraToPython(s.file->scene.sensors.panorama); },
          "The panorama camera: width, height, model, min/max_elevation_deg.")
      .def_property_readonly(
          "floor",
          [](const SceneHandle& s) {
            const auto& sc = s.file->scene;
            return py::make_tuple(sc.floor_min.x(), sc.floor_min.y(), sc.floor_max.x(),
                                  sc.floor_max.y());
          },
          "(x_min, y_min, x_max, y_max) of the floor, metres.")
      .def("__repr__", [](const SceneHandle& s) {
        return "<semloc.Scene '" + s.file->scene.name + "' from " + s.path.string() + ">";
      });

  py::class_<SimulatorHandle>(m, "Simulator",
                              "The scene simulator: meshes loaded, clutter settled, an OpenGL "
                              "context of its own (use one per thread).")
      .def(py::init([](const SceneHandle& scene) {
             py::gil_scoped_release release;
             return SimulatorHandle{scene, std::make_unique<sim::Simulator>(scene.file->scene)};
           }),
           py::arg("scene"))
      .def(
          "render",
          [](SimulatorHandle& s, const py::object& pose, const py::object& width,
             const py::object& height, const py::object& model) {
            const Pose2 T_world_robot = PoseFromPython(pose, "pose");
            const PanoramaCamera camera = CameraWith(s.scene.file->scene, width, height, model);
            sim::RenderedFrame frame;
            {
              py::gil_scoped_release release;
              const auto start = std::chrono::steady_clock::now();
              s.simulator->RenderInto(T_world_robot, camera, frame);
              s.last_render_ms = std::chrono::duration<double, std::milli>(
                                     std::chrono::steady_clock::now() - start)
                                     .count();
            }
            return RenderToPython(std::move(frame));
          },
          py::arg("pose"), py::kw_only(), py::arg("width") = py::none(),
          py::arg("height") = py::none(), py::arg("model") = py::none(),
          "Renders the panorama at pose (x, y, yaw_deg) in the world frame: a dict of rgb "
          "(uint8 H x W x 3), range (float32 metres, inf where nothing is hit), class and "
          "instance (uint16), and annotations (as the dataset's JSON). The arrays own the "
          "rendered images (no copy).")
      .def(
          "render_camera",
          [](SimulatorHandle& s, const py::object& pose) {
            const Pose2 T_world_robot = PoseFromPython(pose, "pose");
            Frame frame;
            {
              py::gil_scoped_release release;
              sim::RenderedCameraFrame rendered = s.simulator->RenderCamera(T_world_robot);
              frame.camera =
                  CameraFrame{std::move(rendered.image), std::move(rendered.annotations), {}};
            }
            return FrameToPython(std::move(frame), {})["camera"];
          },
          py::arg("pose"),
          "Renders the scene's perspective camera on the robot at pose: rgb, range, class, "
          "instance, T_world_camera (4 x 4) and annotations. Raises InputError without one.")
      .def_property_readonly("scene", [](const SimulatorHandle& s) { return s.scene; })
      .def_property_readonly(
          "last_render_ms", [](const SimulatorHandle& s) { return s.last_render_ms; },
          "Wall time of the last render() inside C++ (milliseconds), without the conversion "
          "to Python.")
      .def_property_readonly(
          "landmarks",
          [](const SimulatorHandle& s) { return LandmarksToPython(s.simulator->object_map()); },
          "The landmarks after clutter settling, as Scene.landmarks.");
}

}  // namespace semloc::python

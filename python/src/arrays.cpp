#include "python/src/arrays.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include "core/angles.h"
#include "core/dataset.h"
#include "core/error.h"

namespace semloc::python {

template <typename T>
Image<T> ArrayToImage(const py::array_t<T, py::array::c_style | py::array::forcecast>& array,
                      int channels, const std::string& name) {
  const bool shape_ok =
      channels == 1 ? array.ndim() == 2 : array.ndim() == 3 && array.shape(2) == channels;
  if (!shape_ok || array.shape(0) < 1 || array.shape(1) < 1) {
    std::ostringstream shape;
    shape << "shape (";
    for (py::ssize_t d = 0; d < array.ndim(); ++d) shape << (d ? ", " : "") << array.shape(d);
    shape << ")";
    throw InputError(Problem{.key = name,
                             .value = shape.str(),
                             .expected = channels == 1
                                             ? "expected an array of shape (height, width)"
                                             : "expected an array of shape (height, width, " +
                                                   std::to_string(channels) + ")"});
  }
  Image<T> image(static_cast<int>(array.shape(1)), static_cast<int>(array.shape(0)), channels);
  std::memcpy(image.data.data(), array.data(), image.data.size() * sizeof(T));
  return image;
}

template Image<std::uint8_t> ArrayToImage(
    const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>&, int,
    const std::string&);

py::tuple PoseToPython(const Pose2& pose) {
  return py::make_tuple(pose.x, pose.y, RadToDeg(pose.yaw));
}

Pose2 PoseFromPython(const py::handle& pose, const std::string& name) {
  std::vector<double> values;
  bool numbers = py::isinstance<py::sequence>(pose) && !py::isinstance<py::str>(pose);
  if (numbers) {
    for (const py::handle item : py::reinterpret_borrow<py::sequence>(pose)) {
      if (!py::isinstance<py::float_>(item) && !py::isinstance<py::int_>(item)) {
        numbers = false;
        break;
      }
      values.push_back(item.cast<double>());
    }
  }
  if (!numbers || values.size() != 3 || !std::isfinite(values[0]) || !std::isfinite(values[1]) ||
      !std::isfinite(values[2])) {
    throw InputError(Problem{.key = name,
                             .value = py::str(pose).cast<std::string>(),
                             .expected = "expected (x, y, yaw_deg): three finite numbers"});
  }
  return Pose2{values[0], values[1], DegToRad(values[2])};
}

py::object JsonToPython(const std::string& json_text) {
  static const py::object* loads =
      new py::object(py::module_::import("json").attr("loads"));  // lives as long as Python.
  return (*loads)(json_text);
}

py::object AnnotationsToPython(const FrameAnnotations& annotations) {
  return JsonToPython(AnnotationsToJson(annotations));
}

py::object CameraAnnotationsToPython(const CameraAnnotations& annotations) {
  return JsonToPython(CameraAnnotationsToJson(annotations));
}

py::list LandmarksToPython(const ObjectMap& map) {
  return JsonToPython(ObjectMapToJson(map))["landmarks"];
}

py::array ScanToArray(const LaserScan& scan) {
  const py::ssize_t n = static_cast<py::ssize_t>(scan.points.size());
  const py::ssize_t k = static_cast<py::ssize_t>(kScanColumns.size());
  py::array_t<float> array({n, k});
  auto out = array.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const LaserPoint& p = scan.points[i];
    const float row[] = {p.xyz.x(),
                         p.xyz.y(),
                         p.xyz.z(),
                         p.range,
                         p.true_range,
                         p.time,
                         static_cast<float>(p.status),
                         static_cast<float>(p.instance_id),
                         static_cast<float>(p.class_id)};
    for (py::ssize_t c = 0; c < k; ++c) out(i, c) = row[c];
  }
  return array;
}

py::array OdometryToArray(const std::vector<OdometrySample>& readings) {
  py::array_t<double> array({static_cast<py::ssize_t>(readings.size()), py::ssize_t{3}});
  auto out = array.mutable_unchecked<2>();
  for (size_t i = 0; i < readings.size(); ++i) {
    out(i, 0) = readings[i].timestamp;
    out(i, 1) = readings[i].v;
    out(i, 2) = readings[i].w;
  }
  return array;
}

std::vector<OdometrySample> OdometryFromArray(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& array,
    const std::string& name) {
  if (array.ndim() != 2 || array.shape(1) != 3) {
    throw InputError(Problem{.key = name,
                             .value = std::to_string(array.ndim()) + " dimensions",
                             .expected = "expected an array of shape (N, 3): timestamp, v, w"});
  }
  const auto in = array.unchecked<2>();
  std::vector<OdometrySample> readings(array.shape(0));
  for (size_t i = 0; i < readings.size(); ++i) {
    readings[i] = {.timestamp = in(i, 0), .v = in(i, 1), .w = in(i, 2)};
  }
  return readings;
}

namespace {

void PutImages(py::dict& d, ImageRgb8&& rgb, ImageF32&& range, ImageU16&& class_id,
               ImageU16&& instance_id) {
  if (!rgb.empty()) d["rgb"] = ImageToArray(std::move(rgb));
  if (!range.empty()) d["range"] = ImageToArray(std::move(range));
  if (!class_id.empty()) d["class"] = ImageToArray(std::move(class_id));
  if (!instance_id.empty()) d["instance"] = ImageToArray(std::move(instance_id));
}

py::array IsometryToArray(const Eigen::Isometry3d& T) {
  py::array_t<double> array({py::ssize_t{4}, py::ssize_t{4}});
  auto out = array.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = T.matrix()(r, c);
  }
  return array;
}

}  // namespace

py::dict FrameToPython(Frame&& frame, const std::vector<std::string>& scan_names) {
  py::dict d;
  d["index"] = frame.index;
  d["timestamp"] = frame.timestamp;
  d["pose"] = PoseToPython(frame.T_world_robot);
  d["teleported"] = frame.teleported;
  d["odometry"] = OdometryToArray(frame.odometry);
  Panorama& p = frame.panorama;
  PutImages(d, std::move(p.rgb), std::move(p.range), std::move(p.class_id),
            std::move(p.instance_id));
  d["annotations"] = AnnotationsToPython(frame.annotations);
  py::dict scans;
  for (size_t i = 0; i < frame.scans.size(); ++i) {
    py::dict scan;
    scan["points"] = ScanToArray(frame.scans[i]);
    scan["width"] = frame.scans[i].width;
    scan["height"] = frame.scans[i].height;
    scans[py::str(i < scan_names.size() ? scan_names[i] : "scan" + std::to_string(i))] = scan;
  }
  d["scans"] = scans;
  if (frame.camera) {
    CameraFrame& c = *frame.camera;
    py::dict camera;
    PutImages(camera, std::move(c.image.rgb), std::move(c.image.range), std::move(c.image.class_id),
              std::move(c.image.instance_id));
    camera["T_world_camera"] = IsometryToArray(c.image.T_world_camera);
    camera["annotations"] = CameraAnnotationsToPython(c.annotations);
    if (!c.laser_depth_m.empty()) camera["laser_depth"] = ImageToArray(std::move(c.laser_depth_m));
    d["camera"] = camera;
  }
  return d;
}

}  // namespace semloc::python

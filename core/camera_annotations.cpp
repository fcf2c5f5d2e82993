#include "core/camera_annotations.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/angles.h"
#include "core/error.h"
#include "core/internal/camera_json.h"
#include "core/internal/json_numbers.h"

namespace semloc {

using internal::Round6;

namespace internal {

nlohmann::ordered_json CameraSensorToJson(const CameraSensor& sensor) {
  const PinholeCamera& c = sensor.intrinsics;
  const Eigen::Vector3d& xyz = sensor.mount_xyz_m;
  return {{"width", c.width},
          {"height", c.height},
          {"fx", Round6(c.fx)},
          {"fy", Round6(c.fy)},
          {"cx", Round6(c.cx)},
          {"cy", Round6(c.cy)},
          {"mount",
           {{"xyz", {Round6(xyz.x()), Round6(xyz.y()), Round6(xyz.z())}},
            {"yaw_deg", Round6(RadToDeg(sensor.mount_yaw))},
            {"pitch_deg", Round6(RadToDeg(sensor.mount_pitch))},
            {"roll_deg", Round6(RadToDeg(sensor.mount_roll))}}}};
}

CameraSensor CameraSensorFromJson(const nlohmann::json& j) {
  CameraSensor sensor;
  PinholeCamera& camera = sensor.intrinsics;
  camera.width = j.at("width").get<int>();
  camera.height = j.at("height").get<int>();
  camera.fx = j.at("fx").get<double>();
  camera.fy = j.at("fy").get<double>();
  camera.cx = j.at("cx").get<double>();
  camera.cy = j.at("cy").get<double>();
  const nlohmann::json& mount = j.at("mount");
  const auto xyz = mount.at("xyz").get<std::array<double, 3>>();
  sensor.mount_xyz_m = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  sensor.mount_yaw = DegToRad(mount.at("yaw_deg").get<double>());
  sensor.mount_pitch = DegToRad(mount.at("pitch_deg").get<double>());
  sensor.mount_roll = DegToRad(mount.at("roll_deg").get<double>());
  return sensor;
}

}  // namespace internal

std::string CameraAnnotationsToJson(const CameraAnnotations& a) {
  nlohmann::ordered_json j;
  j["pose"] = {
      {"x", Round6(a.pose.x)}, {"y", Round6(a.pose.y)}, {"yaw_deg", Round6(RadToDeg(a.pose.yaw))}};
  j["camera"] = internal::CameraSensorToJson(a.sensor);
  nlohmann::ordered_json landmarks = nlohmann::ordered_json::array();
  for (const CameraLandmarkAnnotation& l : a.landmarks) {
    nlohmann::ordered_json e;
    e["instance"] = l.instance_id;
    e["class"] = l.class_name;
    e["xyz_camera"] = {Round6(l.xyz_camera.x()), Round6(l.xyz_camera.y()),
                       Round6(l.xyz_camera.z())};
    e["box"] = l.box;
    e["visible_fraction"] = Round6(l.visible_fraction);
    e["visible_pixels"] = l.visible_pixels;
    landmarks.push_back(std::move(e));
  }
  j["landmarks"] = std::move(landmarks);
  return j.dump(1) + "\n";
}

CameraAnnotations CameraAnnotationsFromJson(const std::string& json_text,
                                            const std::string& source) {
  CameraAnnotations a;
  try {
    const nlohmann::json j = nlohmann::json::parse(json_text);
    a.pose.x = j.at("pose").at("x").get<double>();
    a.pose.y = j.at("pose").at("y").get<double>();
    a.pose.yaw = WrapAngle(DegToRad(j.at("pose").at("yaw_deg").get<double>()));
    a.sensor = internal::CameraSensorFromJson(j.at("camera"));
    for (const nlohmann::json& e : j.at("landmarks")) {
      CameraLandmarkAnnotation l;
      l.instance_id = e.at("instance").get<int>();
      l.class_name = e.at("class").get<std::string>();
      const auto p = e.at("xyz_camera").get<std::array<double, 3>>();
      l.xyz_camera = Eigen::Vector3d(p[0], p[1], p[2]);
      l.box = e.at("box").get<std::array<int, 4>>();
      l.visible_fraction = e.at("visible_fraction").get<double>();
      l.visible_pixels = e.at("visible_pixels").get<int>();
      a.landmarks.push_back(std::move(l));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(Problem{.file = source,
                             .expected = std::string("malformed camera annotations: ") + e.what()});
  }
  return a;
}

}  // namespace semloc

#include "core/dataset.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <locale>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/angles.h"
#include "core/camera_annotations.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/internal/camera_json.h"
#include "core/internal/dataset_json.h"
#include "core/pcd_io.h"
#include "core/text_file.h"

namespace semloc {
namespace {

namespace fs = std::filesystem;
using internal::Deg6;
using internal::Fixed;
using internal::Json;
using internal::ModelToJson;

std::string Describe(const PanoramaCamera& camera) {
  return std::to_string(camera.width) + "x" + std::to_string(camera.height);
}

// The camera's files of `frame`, files[first] on (DatasetFrameFiles' order).
void WriteCameraFiles(const fs::path& dir, const std::vector<std::string>& files, size_t first,
                      const DatasetMeta& meta, const Frame& frame) {
  const std::string at = "WriteDatasetFrame: frame " + std::to_string(frame.index);
  if (!frame.camera) throw InputError(at + " has no camera image; meta.json lists a camera");
  const CameraFrame& c = *frame.camera;
  ThrowIfInvalid(c.image.Validate(), at);
  const PinholeCamera& camera = meta.camera_sensor->intrinsics;
  if (c.image.camera.width != camera.width || c.image.camera.height != camera.height) {
    throw InputError(at + ": camera image is " + std::to_string(c.image.camera.width) + "x" +
                     std::to_string(c.image.camera.height) + ", meta.json says " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  WriteRgbPng(dir / files[first], c.image.rgb);
  WriteRangeTiff(dir / files[first + 1], c.image.range);
  WriteU16Png(dir / files[first + 2], c.image.class_id);
  WriteU16Png(dir / files[first + 3], c.image.instance_id);
  WriteTextFile(dir / files[first + 4], CameraAnnotationsToJson(c.annotations));
  if (meta.camera_laser_depth) {
    if (c.laser_depth_m.width != camera.width || c.laser_depth_m.height != camera.height) {
      throw InputError(at + " has no laser depth of the camera's size; meta.json lists one");
    }
    WriteRangeTiff(dir / files[first + 5], c.laser_depth_m);
  }
}

}  // namespace

std::string LaserKind(const LaserModel& model) {
  switch (model.index()) {
    case 0:
      return "laser_2d";
    case 1:
      return "laser_3d";
    default:
      return "tilting_laser";
  }
}

std::vector<DatasetLaser> DatasetLasersOf(const PlanarLaserModel* laser_2d,
                                          const SpinningLaserModel* laser_3d,
                                          const TiltingLaserModel* tilting_laser) {
  std::vector<DatasetLaser> lasers;
  // The first laser takes scan/ (docs/formats.md); the others get a folder named by their kind.
  auto folder = [&](const char* own) { return lasers.empty() ? std::string("scan") : own; };
  if (laser_2d) lasers.push_back({folder("scan_2d"), *laser_2d});
  if (laser_3d) lasers.push_back({folder("scan_3d"), *laser_3d});
  if (tilting_laser) lasers.push_back({folder("scan_tilting"), *tilting_laser});
  return lasers;
}

std::string DatasetMeta::Validate() const {
  std::string errors;
  if (scene_name.empty()) errors += "DatasetMeta.scene_name is empty: expected the scene's name\n";
  if (num_frames < 1) {
    errors += "DatasetMeta.num_frames = " + std::to_string(num_frames) + ": must be >= 1\n";
  }
  errors += camera.Validate();
  if (!errors.empty() && errors.back() != '\n') errors += '\n';
  if (!(camera_height > 0.0) || !std::isfinite(camera_height)) {
    errors += "DatasetMeta.camera_height: must be a finite number > 0 (metres)\n";
  }
  for (size_t i = 0; i < lasers.size(); ++i) {
    const std::string v = std::visit([](const auto& m) { return m.Validate(); }, lasers[i].model);
    if (!v.empty()) errors += "DatasetMeta.lasers[" + std::to_string(i) + "]: " + v + "\n";
    if (lasers[i].folder.empty()) {
      errors += "DatasetMeta.lasers[" + std::to_string(i) + "].folder is empty\n";
    }
  }
  if (camera_sensor) {
    const std::string v = camera_sensor->Validate();
    if (!v.empty()) errors += "DatasetMeta.camera_sensor: " + v;
    if (!errors.empty() && errors.back() != '\n') errors += '\n';
  } else if (camera_laser_depth) {
    errors += "DatasetMeta.camera_laser_depth without a camera_sensor\n";
  }
  if (!errors.empty()) errors.pop_back();
  return errors;
}

std::string DatasetFrameStem(int index) {
  std::ostringstream out;
  out << std::setw(6) << std::setfill('0') << index;
  return out.str();
}

std::vector<std::string> DatasetFrameFiles(const DatasetMeta& meta, int index) {
  const std::string stem = DatasetFrameStem(index);
  std::vector<std::string> files = {"rgb/" + stem + ".png", "range/" + stem + ".tiff",
                                    "class/" + stem + ".png", "instance/" + stem + ".png",
                                    "annotations/" + stem + ".json"};
  for (const DatasetLaser& laser : meta.lasers) files.push_back(laser.folder + "/" + stem + ".pcd");
  if (meta.camera_sensor) {
    for (const char* f : {"camera/rgb/", "camera/range/", "camera/class/", "camera/instance/",
                          "camera/annotations/"}) {
      const std::string name = f;
      const bool tiff = name == "camera/range/";
      const bool json = name == "camera/annotations/";
      files.push_back(name + stem + (tiff ? ".tiff" : json ? ".json" : ".png"));
    }
    if (meta.camera_laser_depth) files.push_back("camera/laser_depth/" + stem + ".tiff");
  }
  return files;
}

std::string GroundTruthToTum(const std::vector<StampedPose>& poses, double camera_height) {
  std::string text =
      "# semloc-dataset/1 ground truth: camera pose in W (TUM)\n"
      "# timestamp tx ty tz qx qy qz qw\n";
  for (const StampedPose& p : poses) {
    // A yaw about z: q = (0, 0, sin(yaw/2), cos(yaw/2)); qw >= 0 since |yaw| <= pi.
    const double half = 0.5 * p.T_world_robot.yaw;
    text += Fixed(p.timestamp, 6) + " " + Fixed(p.T_world_robot.x, 9) + " " +
            Fixed(p.T_world_robot.y, 9) + " " + Fixed(camera_height, 9) + " " + Fixed(0.0, 9) +
            " " + Fixed(0.0, 9) + " " + Fixed(std::sin(half), 9) + " " + Fixed(std::cos(half), 9) +
            "\n";
  }
  return text;
}

std::string OdometryToText(const std::vector<OdometrySample>& odometry) {
  std::string text = "# semloc-dataset/1 odometry: timestamp v w (s, m/s, rad/s)\n";
  for (const OdometrySample& s : odometry) {
    text += Fixed(s.timestamp, 6) + " " + Fixed(s.v, 9) + " " + Fixed(s.w, 9) + "\n";
  }
  return text;
}

std::string ObjectMapToJson(const ObjectMap& map) {
  Json landmarks = Json::array();
  for (const Landmark& l : map.landmarks) {
    landmarks.push_back(Json{{"id", l.instance_id},
                             {"class", map.ClassName(l.class_id)},
                             {"x", l.xyz_world.x()},
                             {"y", l.xyz_world.y()},
                             {"z", l.xyz_world.z()},
                             {"yaw_deg", Deg6(l.yaw)}});
  }
  Json out{{"classes", map.class_names}, {"landmarks", std::move(landmarks)}};
  if (!map.class_extents.empty()) {
    Json extents = Json::array();
    for (const VerticalExtent& e : map.class_extents) {
      extents.push_back(Json{{"bottom_m", e.bottom_m}, {"top_m", e.top_m}});
    }
    out["class_extents"] = std::move(extents);
  }
  return out.dump(1) + "\n";
}

std::string DatasetMetaToJson(const DatasetMeta& meta) {
  Json lasers = Json::array();
  for (const DatasetLaser& laser : meta.lasers) {
    lasers.push_back(
        Json{{"folder", laser.folder},
             {"kind", LaserKind(laser.model)},
             {"model", std::visit([](const auto& m) { return ModelToJson(m); }, laser.model)}});
  }
  Json degradation = Json::object();
  for (const auto& [name, value] : meta.degradation) degradation[name] = value;
  Json j{{"format", kDatasetFormat},
         {"scene", meta.scene_name},
         {"seed", meta.seed},
         {"frames", meta.num_frames},
         {"semloc_version", meta.semloc_version},
         {"panorama",
          {{"width", meta.camera.width},
           {"height", meta.camera.height},
           {"model", ToString(meta.camera.model)},
           {"min_elevation_deg", Deg6(meta.camera.min_elevation)},
           {"max_elevation_deg", Deg6(meta.camera.max_elevation)}}},
         {"camera_height", meta.camera_height},
         {"lasers", std::move(lasers)},
         {"odometry",
          {{"rate_hz", meta.odometry.rate_hz},
           {"sigma_v", meta.odometry.sigma_v_mps},
           {"sigma_w_deg", Deg6(meta.odometry.sigma_w_radps)}}},
         {"degradation", degradation}};
  // Odometer faults only when set, so datasets without them keep their bytes.
  if (meta.odometry.slip != 0.0) j["odometry"]["slip"] = meta.odometry.slip;
  if (meta.odometry.bias_w_radps != 0.0) {
    j["odometry"]["bias_w_deg"] = Deg6(meta.odometry.bias_w_radps);
  }
  if (meta.odometry.dropout != 0.0) j["odometry"]["dropout"] = meta.odometry.dropout;
  if (meta.camera_sensor) {
    Json camera = internal::CameraSensorToJson(*meta.camera_sensor);
    camera["laser_depth"] = meta.camera_laser_depth;
    j["camera"] = std::move(camera);
  }
  return j.dump(1) + "\n";
}

void WriteDatasetCommonFiles(const fs::path& dir, const DatasetMeta& meta,
                             const std::string& scene_yaml, const ObjectMap& map,
                             const std::vector<StampedPose>& ground_truth,
                             const std::vector<OdometrySample>& odometry) {
  ThrowIfInvalid(meta.Validate());
  if (static_cast<int>(ground_truth.size()) != meta.num_frames) {
    throw InputError("WriteDatasetCommonFiles: " + std::to_string(ground_truth.size()) +
                     " ground-truth poses for " + std::to_string(meta.num_frames) + " frames");
  }
  fs::create_directories(dir);
  WriteTextFile(dir / "scene.yaml", scene_yaml);
  WriteTextFile(dir / "map.json", ObjectMapToJson(map));
  WriteTextFile(dir / "groundtruth.txt", GroundTruthToTum(ground_truth, meta.camera_height));
  WriteTextFile(dir / "odometry.txt", OdometryToText(odometry));
}

void WriteDatasetFrame(const fs::path& dir, const DatasetMeta& meta, const Frame& frame) {
  ThrowIfInvalid(frame.panorama.Validate(), "WriteDatasetFrame");
  const PanoramaCamera& c = meta.camera;
  if (frame.panorama.camera.width != c.width || frame.panorama.camera.height != c.height) {
    throw InputError("WriteDatasetFrame: frame " + std::to_string(frame.index) + " is " +
                     Describe(frame.panorama.camera) + ", meta.json says " + Describe(c));
  }
  if (frame.scans.size() != meta.lasers.size()) {
    throw InputError("WriteDatasetFrame: frame " + std::to_string(frame.index) + " has " +
                     std::to_string(frame.scans.size()) + " scans for " +
                     std::to_string(meta.lasers.size()) + " lasers");
  }
  const std::vector<std::string> files = DatasetFrameFiles(meta, frame.index);
  for (const std::string& f : files) fs::create_directories((dir / f).parent_path());
  WriteRgbPng(dir / files[0], frame.panorama.rgb);
  WriteRangeTiff(dir / files[1], frame.panorama.range);
  WriteU16Png(dir / files[2], frame.panorama.class_id);
  WriteU16Png(dir / files[3], frame.panorama.instance_id);
  WriteTextFile(dir / files[4], AnnotationsToJson(frame.annotations));
  for (size_t i = 0; i < frame.scans.size(); ++i)
    WriteLaserScanPcd(dir / files[5 + i], frame.scans[i]);
  if (meta.camera_sensor) WriteCameraFiles(dir, files, 5 + frame.scans.size(), meta, frame);
}

void WriteDatasetMeta(const fs::path& dir, const DatasetMeta& meta) {
  ThrowIfInvalid(meta.Validate());
  fs::create_directories(dir);
  WriteTextFile(dir / "meta.json", DatasetMetaToJson(meta));
}

}  // namespace semloc

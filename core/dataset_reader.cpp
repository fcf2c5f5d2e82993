#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/angles.h"
#include "core/dataset.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/internal/camera_json.h"
#include "core/internal/dataset_json.h"
#include "core/pcd_io.h"
#include "core/text_file.h"

namespace semloc {
namespace {

namespace fs = std::filesystem;
using internal::CameraSensorFromJson;
using internal::ModelFromJson;

// Parses whitespace-separated numbers of one line; false if the count differs or a token is
// not a finite number.
bool ParseNumbers(const std::string& line, size_t count, std::vector<double>& values) {
  values.clear();
  std::istringstream stream(line);
  for (std::string token; stream >> token;) {
    try {
      size_t used = 0;
      const double value = std::stod(token, &used);
      if (used != token.size() || !std::isfinite(value)) return false;
      values.push_back(value);
    } catch (const std::exception&) {
      return false;
    }
  }
  return values.size() == count;
}

// The non-empty, non-comment lines of a text file with their 1-based line numbers.
std::vector<std::pair<int, std::string>> DataLines(const std::string& text) {
  std::vector<std::pair<int, std::string>> lines;
  std::istringstream stream(text);
  int number = 0;
  for (std::string line; std::getline(stream, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    lines.emplace_back(number, line);
  }
  return lines;
}

std::string Describe(const PanoramaCamera& camera) {
  return std::to_string(camera.width) + "x" + std::to_string(camera.height);
}

template <typename T>
void CheckCameraImageSize(const Image<T>& image, const PinholeCamera& camera,
                          const fs::path& file) {
  if (image.width != camera.width || image.height != camera.height) {
    throw InputError(
        Problem{.file = file.string(),
                .value = std::to_string(image.width) + "x" + std::to_string(image.height),
                .expected = "expected the " + std::to_string(camera.width) + "x" +
                            std::to_string(camera.height) + " camera image of meta.json"});
  }
}

template <typename T>
void CheckImageSize(const Image<T>& image, const PanoramaCamera& camera, const fs::path& file) {
  if (image.width != camera.width || image.height != camera.height) {
    throw InputError(
        Problem{.file = file.string(),
                .value = std::to_string(image.width) + "x" + std::to_string(image.height),
                .expected = "expected the " + Describe(camera) + " panorama of meta.json"});
  }
}

// meta.json; its absence is what marks an incomplete (or foreign) folder.
DatasetMeta ReadMetaJson(const fs::path& dir) {
  const fs::path meta_file = dir / "meta.json";
  if (!fs::is_directory(dir)) {
    throw InputError(Problem{.file = dir.string(),
                             .expected = "not a folder: expected a "
                                         "semloc-dataset/1 dataset"});
  }
  if (!fs::exists(meta_file)) {
    throw InputError(Problem{.file = meta_file.string(),
                             .expected = "missing: not a complete semloc-dataset/1 dataset (a "
                                         "writer that stopped early leaves no meta.json)"});
  }
  DatasetMeta meta;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadTextFile(meta_file));
    const std::string format = j.at("format").get<std::string>();
    if (format != kDatasetFormat) {
      throw InputError(Problem{.file = meta_file.string(),
                               .key = "format",
                               .value = format,
                               .expected = std::string("expected ") + kDatasetFormat});
    }
    meta.scene_name = j.at("scene").get<std::string>();
    meta.seed = j.at("seed").get<std::uint64_t>();
    meta.num_frames = j.at("frames").get<int>();
    meta.semloc_version = j.at("semloc_version").get<std::string>();
    const nlohmann::json& p = j.at("panorama");
    meta.camera.width = p.at("width").get<int>();
    meta.camera.height = p.at("height").get<int>();
    meta.camera.model = ParsePanoramaModel(p.at("model").get<std::string>(), "panorama.model");
    meta.camera.min_elevation = DegToRad(p.at("min_elevation_deg").get<double>());
    meta.camera.max_elevation = DegToRad(p.at("max_elevation_deg").get<double>());
    meta.camera_height = j.at("camera_height").get<double>();
    for (const nlohmann::json& l : j.at("lasers")) {
      meta.lasers.push_back(
          DatasetLaser{.folder = l.at("folder").get<std::string>(),
                       .model = ModelFromJson(l.at("kind").get<std::string>(), l.at("model"))});
    }
    const nlohmann::json& o = j.at("odometry");
    meta.odometry = OdometryModel{.rate_hz = o.at("rate_hz").get<double>(),
                                  .sigma_v_mps = o.at("sigma_v").get<double>(),
                                  .sigma_w_radps = DegToRad(o.at("sigma_w_deg").get<double>()),
                                  .slip = o.value("slip", 0.0),
                                  .bias_w_radps = DegToRad(o.value("bias_w_deg", 0.0)),
                                  .dropout = o.value("dropout", 0.0)};
    for (const auto& [name, value] : j.at("degradation").items()) {
      meta.degradation.emplace_back(name, value.get<double>());
    }
    if (j.contains("camera")) {
      meta.camera_sensor = CameraSensorFromJson(j["camera"]);
      meta.camera_laser_depth = j["camera"].at("laser_depth").get<bool>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(Problem{.file = meta_file.string(),
                             .expected = std::string("malformed meta.json: ") + e.what()});
  } catch (const std::invalid_argument& e) {
    throw InputError(Problem{.file = meta_file.string(), .key = "lasers", .expected = e.what()});
  }
  const std::string invalid = meta.Validate();
  if (!invalid.empty()) throw InputError(Problem{.file = meta_file.string(), .expected = invalid});

  return meta;
}

ObjectMap ReadMapJson(const fs::path& dir) {
  ObjectMap map;
  const fs::path map_file = dir / "map.json";
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadTextFile(map_file));
    map.class_names = j.at("classes").get<std::vector<std::string>>();
    for (const nlohmann::json& l : j.at("landmarks")) {
      const std::string name = l.at("class").get<std::string>();
      const std::optional<int> class_id = map.ClassId(name);
      if (!class_id) {
        throw InputError(Problem{.file = map_file.string(),
                                 .key = "landmarks[].class",
                                 .value = name,
                                 .expected = "expected one of the map's classes"});
      }
      map.landmarks.push_back(Landmark{
          .instance_id = l.at("id").get<int>(),
          .class_id = *class_id,
          .xyz_world = {l.at("x").get<double>(), l.at("y").get<double>(), l.at("z").get<double>()},
          .yaw = WrapAngle(DegToRad(l.at("yaw_deg").get<double>()))});
    }
    if (j.contains("class_extents")) {
      for (const nlohmann::json& e : j.at("class_extents")) {
        map.class_extents.push_back(
            {.bottom_m = e.at("bottom_m").get<double>(), .top_m = e.at("top_m").get<double>()});
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(Problem{.file = map_file.string(),
                             .expected = std::string("malformed map.json: ") + e.what()});
  }
  const std::string map_invalid = map.Validate();
  if (!map_invalid.empty()) {
    throw InputError(Problem{.file = map_file.string(), .expected = map_invalid});
  }

  return map;
}

// groundtruth.txt (TUM): one pose per frame.
std::vector<StampedPose> ReadGroundTruth(const fs::path& dir, int num_frames) {
  std::vector<StampedPose> ground_truth;
  const fs::path gt_file = dir / "groundtruth.txt";
  std::vector<double> v;
  for (const auto& [number, line] : DataLines(ReadTextFile(gt_file))) {
    if (!ParseNumbers(line, 8, v)) {
      throw InputError(Problem{.file = gt_file.string(),
                               .line = number,
                               .value = line,
                               .expected = "expected 8 finite numbers: timestamp tx ty tz qx qy "
                                           "qz qw (TUM)"});
    }
    const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
    if (std::abs(norm - 1.0) > 1e-6 || std::abs(v[4]) > 1e-6 || std::abs(v[5]) > 1e-6) {
      throw InputError(Problem{.file = gt_file.string(),
                               .line = number,
                               .value = line,
                               .expected = "expected a unit quaternion of a rotation about z"});
    }
    ground_truth.push_back(StampedPose{
        .timestamp = v[0], .T_world_robot = {v[1], v[2], WrapAngle(2.0 * std::atan2(v[6], v[7]))}});
  }
  if (static_cast<int>(ground_truth.size()) != num_frames) {
    throw InputError(Problem{.file = gt_file.string(),
                             .value = std::to_string(ground_truth.size()) + " poses",
                             .expected = "expected one pose per frame: meta.json says " +
                                         std::to_string(num_frames) + " frames"});
  }

  return ground_truth;
}

std::vector<OdometrySample> ReadOdometry(const fs::path& dir) {
  std::vector<OdometrySample> odometry;
  std::vector<double> v;
  const fs::path odo_file = dir / "odometry.txt";
  for (const auto& [number, line] : DataLines(ReadTextFile(odo_file))) {
    if (!ParseNumbers(line, 3, v)) {
      throw InputError(Problem{.file = odo_file.string(),
                               .line = number,
                               .value = line,
                               .expected = "expected 3 finite numbers: timestamp v w"});
    }
    odometry.push_back(OdometrySample{.timestamp = v[0], .v = v[1], .w = v[2]});
  }

  return odometry;
}

// Every frame file, so a dataset with holes (an unmerged shard) is rejected up front.
void CheckFrameFiles(const fs::path& dir, const DatasetMeta& meta) {
  std::vector<Problem> missing;
  for (int i = 0; i < meta.num_frames; ++i) {
    for (const std::string& f : DatasetFrameFiles(meta, i)) {
      if (!fs::exists(dir / f)) {
        missing.push_back(Problem{.file = (dir / f).string(),
                                  .expected = "missing: frame " + std::to_string(i) + " of " +
                                              std::to_string(meta.num_frames) +
                                              " (an incomplete dataset, or one shard only)"});
      }
    }
  }
  if (!missing.empty()) {
    // The first few say enough; a thousand lines would hide the point.
    if (missing.size() > 10) {
      const size_t more = missing.size() - 10;
      missing.resize(10);
      missing.push_back(Problem{.file = dir.string(),
                                .expected = std::to_string(more) + " more frame files missing"});
    }
    throw InputError(std::move(missing));
  }
}

}  // namespace

DatasetReader::DatasetReader(const fs::path& dir)
    : dir_(dir),
      meta_(ReadMetaJson(dir)),
      map_(ReadMapJson(dir)),
      ground_truth_(ReadGroundTruth(dir, meta_.num_frames)),
      odometry_(ReadOdometry(dir)) {
  CheckFrameFiles(dir, meta_);
}

// groundtruth.txt keeps 6 decimals of the time, as odometry.txt does, so times are compared with
// half a microsecond of slack.
constexpr double kTimeSlack = 5e-7;

std::vector<OdometrySample> DatasetReader::OdometryOfFrame(int index) const {
  const double end = ground_truth_.at(index).timestamp;
  const double begin = index > 0 ? ground_truth_.at(index - 1).timestamp : -INFINITY;
  std::vector<OdometrySample> readings;
  for (const OdometrySample& s : odometry_) {
    if (s.timestamp > begin + kTimeSlack && s.timestamp <= end + kTimeSlack) readings.push_back(s);
  }
  return readings;
}

std::vector<OdometrySample> DatasetReader::OdometrySinceFrame(int from, int to) const {
  const double begin = ground_truth_.at(from).timestamp;
  const double end = ground_truth_.at(to).timestamp;
  std::vector<OdometrySample> readings;
  if (odometry_.empty()) return readings;
  size_t k = 0;
  while (k + 1 < odometry_.size() && odometry_[k + 1].timestamp <= begin + kTimeSlack) ++k;
  readings.push_back(odometry_[k]);
  for (++k; k < odometry_.size() && odometry_[k].timestamp <= end + kTimeSlack; ++k) {
    readings.push_back(odometry_[k]);
  }
  return readings;
}

Frame DatasetReader::ReadFrame(int index) const {
  if (index < 0 || index >= meta_.num_frames) {
    throw std::out_of_range("DatasetReader::ReadFrame(" + std::to_string(index) + "): " +
                            dir_.string() + " has " + std::to_string(meta_.num_frames) + " frames");
  }
  const std::vector<std::string> files = DatasetFrameFiles(meta_, index);
  Frame frame;
  frame.index = index;
  if (index > 0) frame.odometry = OdometrySinceFrame(index - 1, index);
  frame.timestamp = ground_truth_[index].timestamp;
  frame.T_world_robot = ground_truth_[index].T_world_robot;
  frame.panorama.camera = meta_.camera;
  frame.panorama.rgb = ReadRgbPng(dir_ / files[0]);
  CheckImageSize(frame.panorama.rgb, meta_.camera, dir_ / files[0]);
  frame.panorama.range = ReadRangeTiff(dir_ / files[1]);
  CheckImageSize(frame.panorama.range, meta_.camera, dir_ / files[1]);
  frame.panorama.class_id = ReadU16Png(dir_ / files[2]);
  CheckImageSize(frame.panorama.class_id, meta_.camera, dir_ / files[2]);
  frame.panorama.instance_id = ReadU16Png(dir_ / files[3]);
  CheckImageSize(frame.panorama.instance_id, meta_.camera, dir_ / files[3]);
  frame.annotations =
      AnnotationsFromJson(ReadTextFile(dir_ / files[4]), (dir_ / files[4]).string());
  for (size_t i = 0; i < meta_.lasers.size(); ++i) {
    frame.scans.push_back(ReadLaserScanPcd(dir_ / files[5 + i]));
  }
  if (meta_.camera_sensor) {
    const size_t first = 5 + meta_.lasers.size();
    const PinholeCamera& camera = meta_.camera_sensor->intrinsics;
    CameraFrame c;
    c.image.camera = camera;
    c.image.rgb = ReadRgbPng(dir_ / files[first]);
    CheckCameraImageSize(c.image.rgb, camera, dir_ / files[first]);
    c.image.range = ReadRangeTiff(dir_ / files[first + 1]);
    CheckCameraImageSize(c.image.range, camera, dir_ / files[first + 1]);
    c.image.class_id = ReadU16Png(dir_ / files[first + 2]);
    CheckCameraImageSize(c.image.class_id, camera, dir_ / files[first + 2]);
    c.image.instance_id = ReadU16Png(dir_ / files[first + 3]);
    CheckCameraImageSize(c.image.instance_id, camera, dir_ / files[first + 3]);
    const fs::path annotations = dir_ / files[first + 4];
    c.annotations = CameraAnnotationsFromJson(ReadTextFile(annotations), annotations.string());
    c.image.T_world_camera = CameraPoseInWorld(frame.T_world_robot, *meta_.camera_sensor);
    if (meta_.camera_laser_depth) {
      c.laser_depth_m = ReadRangeTiff(dir_ / files[first + 5]);
      CheckCameraImageSize(c.laser_depth_m, camera, dir_ / files[first + 5]);
    }
    frame.camera = std::move(c);
  }
  return frame;
}

DatasetFrameSource::DatasetFrameSource(const DatasetReader& dataset, int first_frame,
                                       int num_frames)
    : dataset_(dataset), first_frame_(first_frame), num_frames_(num_frames) {
  if (first_frame < 0 || first_frame >= dataset.num_frames()) {
    throw InputError(Problem{.key = "first frame",
                             .value = std::to_string(first_frame),
                             .expected = "expected a frame of the dataset " +
                                         dataset.dir().string() + ", in [0, " +
                                         std::to_string(dataset.num_frames()) + ")"});
  }
  if (num_frames < 1 || first_frame + num_frames > dataset.num_frames()) {
    throw InputError(Problem{.key = "frames",
                             .value = std::to_string(num_frames),
                             .expected = "at most " + std::to_string(dataset.num_frames()) +
                                         ": the dataset " + dataset.dir().string() + " has " +
                                         std::to_string(dataset.num_frames()) + " frames"});
  }
}

std::optional<Frame> DatasetFrameSource::Next() {
  if (next_ == num_frames_) return std::nullopt;
  Frame frame = dataset_.ReadFrame(first_frame_ + next_);
  if (next_ == 0) frame.odometry.clear();  // the first frame of this sequence.
  ++next_;
  return frame;
}

}  // namespace semloc

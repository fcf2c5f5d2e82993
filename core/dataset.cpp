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
#include "core/error.h"
#include "core/image_io.h"
#include "core/pcd_io.h"

namespace semloc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Fixed-decimal text of `value`: identical values always give identical bytes, whatever the
// global locale.
std::string Fixed(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

// Degrees in user-facing files keep 6 decimals, as annotations.json does: a typed value such as
// -30 then reads back as the same double, and files carry no float noise.
double Deg6(double radians) { return std::round(RadToDeg(radians) * 1e6) / 1e6; }

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Problem{.file = path.string(), .expected = "file not found"});
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// --- Sensor models as JSON: the scene's keys (scenes/README.md), degrees where a person reads.

Json NoiseToJson(const LaserNoise& n) {
  return Json{{"range_sigma", n.range_sigma_m},
              {"dropout_probability", n.dropout_probability},
              {"max_range_probability", n.max_range_probability},
              {"angular_jitter_deg", Deg6(n.angular_jitter_sigma)},
              {"no_return_as_max_range", n.no_return_as_max_range}};
}

LaserNoise NoiseFromJson(const nlohmann::json& j) {
  return LaserNoise{.range_sigma_m = j.at("range_sigma").get<double>(),
                    .dropout_probability = j.at("dropout_probability").get<double>(),
                    .max_range_probability = j.at("max_range_probability").get<double>(),
                    .angular_jitter_sigma = DegToRad(j.at("angular_jitter_deg").get<double>()),
                    .no_return_as_max_range = j.at("no_return_as_max_range").get<bool>()};
}

Json ModelToJson(const PlanarLaserModel& m) {
  return Json{{"fov_deg", Deg6(m.fov)},           {"resolution_deg", Deg6(m.angular_resolution)},
              {"mount_height", m.mount_height_m}, {"scan_rate_hz", m.scan_rate_hz},
              {"min_range", m.range.min_range_m}, {"max_range", m.range.max_range_m},
              {"noise", NoiseToJson(m.noise)}};
}

Json ModelToJson(const SpinningLaserModel& m) {
  return Json{{"beams", m.beams},
              {"columns", m.columns},
              {"min_elevation_deg", Deg6(m.min_elevation)},
              {"max_elevation_deg", Deg6(m.max_elevation)},
              {"mount_height", m.mount_height_m},
              {"rotation_rate_hz", m.rotation_rate_hz},
              {"min_range", m.range.min_range_m},
              {"max_range", m.range.max_range_m},
              {"noise", NoiseToJson(m.noise)}};
}

Json ModelToJson(const TiltingLaserModel& m) {
  return Json{{"resolution_deg", Deg6(m.vertical_resolution)},
              {"line_rate_hz", m.line_rate_hz},
              {"pan_rate_deg_s", Deg6(m.pan_rate)},
              {"pan_min_deg", Deg6(m.pan_min)},
              {"pan_max_deg", Deg6(m.pan_max)},
              {"min_elevation_deg", Deg6(m.min_elevation)},
              {"max_elevation_deg", Deg6(m.max_elevation)},
              {"mount_height", m.mount_height_m},
              {"min_range", m.range.min_range_m},
              {"max_range", m.range.max_range_m},
              {"noise", NoiseToJson(m.noise)}};
}

LaserRangeLimits RangeFromJson(const nlohmann::json& j) {
  return LaserRangeLimits{.min_range_m = j.at("min_range").get<double>(),
                          .max_range_m = j.at("max_range").get<double>()};
}

LaserModel ModelFromJson(const std::string& kind, const nlohmann::json& j) {
  if (kind == "laser_2d") {
    return PlanarLaserModel{.fov = DegToRad(j.at("fov_deg").get<double>()),
                            .angular_resolution = DegToRad(j.at("resolution_deg").get<double>()),
                            .mount_height_m = j.at("mount_height").get<double>(),
                            .scan_rate_hz = j.at("scan_rate_hz").get<double>(),
                            .range = RangeFromJson(j),
                            .noise = NoiseFromJson(j.at("noise"))};
  }
  if (kind == "laser_3d") {
    return SpinningLaserModel{.beams = j.at("beams").get<int>(),
                              .min_elevation = DegToRad(j.at("min_elevation_deg").get<double>()),
                              .max_elevation = DegToRad(j.at("max_elevation_deg").get<double>()),
                              .columns = j.at("columns").get<int>(),
                              .mount_height_m = j.at("mount_height").get<double>(),
                              .rotation_rate_hz = j.at("rotation_rate_hz").get<double>(),
                              .range = RangeFromJson(j),
                              .noise = NoiseFromJson(j.at("noise"))};
  }
  if (kind == "tilting_laser") {
    return TiltingLaserModel{.vertical_resolution = DegToRad(j.at("resolution_deg").get<double>()),
                             .line_rate_hz = j.at("line_rate_hz").get<double>(),
                             .pan_rate = DegToRad(j.at("pan_rate_deg_s").get<double>()),
                             .pan_min = DegToRad(j.at("pan_min_deg").get<double>()),
                             .pan_max = DegToRad(j.at("pan_max_deg").get<double>()),
                             .min_elevation = DegToRad(j.at("min_elevation_deg").get<double>()),
                             .max_elevation = DegToRad(j.at("max_elevation_deg").get<double>()),
                             .mount_height_m = j.at("mount_height").get<double>(),
                             .range = RangeFromJson(j),
                             .noise = NoiseFromJson(j.at("noise"))};
  }
  throw std::invalid_argument("unknown laser kind '" + kind +
                              "'; expected laser_2d, laser_3d or tilting_laser");
}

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
void CheckImageSize(const Image<T>& image, const PanoramaCamera& camera, const fs::path& file) {
  if (image.width != camera.width || image.height != camera.height) {
    throw InputError(
        Problem{.file = file.string(),
                .value = std::to_string(image.width) + "x" + std::to_string(image.height),
                .expected = "expected the " + Describe(camera) + " panorama of meta.json"});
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
  // The first laser takes DESIGN.md's scan/; the others get a folder named by their kind.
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
  const Json j{{"format", kDatasetFormat},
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
  WriteText(dir / "scene.yaml", scene_yaml);
  WriteText(dir / "map.json", ObjectMapToJson(map));
  WriteText(dir / "groundtruth.txt", GroundTruthToTum(ground_truth, meta.camera_height));
  WriteText(dir / "odometry.txt", OdometryToText(odometry));
}

void WriteDatasetFrame(const fs::path& dir, const DatasetMeta& meta, const DatasetFrame& frame) {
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
  WriteText(dir / files[4], AnnotationsToJson(frame.annotations));
  for (size_t i = 0; i < frame.scans.size(); ++i)
    WriteLaserScanPcd(dir / files[5 + i], frame.scans[i]);
}

void WriteDatasetMeta(const fs::path& dir, const DatasetMeta& meta) {
  ThrowIfInvalid(meta.Validate());
  fs::create_directories(dir);
  WriteText(dir / "meta.json", DatasetMetaToJson(meta));
}

DatasetReader::DatasetReader(const fs::path& dir) : dir_(dir) {
  // meta.json: its absence is what marks an incomplete (or foreign) folder.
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
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadText(meta_file));
    const std::string format = j.at("format").get<std::string>();
    if (format != kDatasetFormat) {
      throw InputError(Problem{.file = meta_file.string(),
                               .key = "format",
                               .value = format,
                               .expected = std::string("expected ") + kDatasetFormat});
    }
    meta_.scene_name = j.at("scene").get<std::string>();
    meta_.seed = j.at("seed").get<std::uint64_t>();
    meta_.num_frames = j.at("frames").get<int>();
    meta_.semloc_version = j.at("semloc_version").get<std::string>();
    const nlohmann::json& p = j.at("panorama");
    meta_.camera.width = p.at("width").get<int>();
    meta_.camera.height = p.at("height").get<int>();
    meta_.camera.model = ParsePanoramaModel(p.at("model").get<std::string>(), "panorama.model");
    meta_.camera.min_elevation = DegToRad(p.at("min_elevation_deg").get<double>());
    meta_.camera.max_elevation = DegToRad(p.at("max_elevation_deg").get<double>());
    meta_.camera_height = j.at("camera_height").get<double>();
    for (const nlohmann::json& l : j.at("lasers")) {
      meta_.lasers.push_back(
          DatasetLaser{.folder = l.at("folder").get<std::string>(),
                       .model = ModelFromJson(l.at("kind").get<std::string>(), l.at("model"))});
    }
    const nlohmann::json& o = j.at("odometry");
    meta_.odometry = OdometryModel{.rate_hz = o.at("rate_hz").get<double>(),
                                   .sigma_v_mps = o.at("sigma_v").get<double>(),
                                   .sigma_w_radps = DegToRad(o.at("sigma_w_deg").get<double>())};
    for (const auto& [name, value] : j.at("degradation").items()) {
      meta_.degradation.emplace_back(name, value.get<double>());
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(Problem{.file = meta_file.string(),
                             .expected = std::string("malformed meta.json: ") + e.what()});
  } catch (const std::invalid_argument& e) {
    throw InputError(Problem{.file = meta_file.string(), .key = "lasers", .expected = e.what()});
  }
  const std::string invalid = meta_.Validate();
  if (!invalid.empty()) throw InputError(Problem{.file = meta_file.string(), .expected = invalid});

  // map.json
  const fs::path map_file = dir / "map.json";
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadText(map_file));
    map_.class_names = j.at("classes").get<std::vector<std::string>>();
    for (const nlohmann::json& l : j.at("landmarks")) {
      const std::string name = l.at("class").get<std::string>();
      const std::optional<int> class_id = map_.ClassId(name);
      if (!class_id) {
        throw InputError(Problem{.file = map_file.string(),
                                 .key = "landmarks[].class",
                                 .value = name,
                                 .expected = "expected one of the map's classes"});
      }
      map_.landmarks.push_back(Landmark{
          .instance_id = l.at("id").get<int>(),
          .class_id = *class_id,
          .xyz_world = {l.at("x").get<double>(), l.at("y").get<double>(), l.at("z").get<double>()},
          .yaw = WrapAngle(DegToRad(l.at("yaw_deg").get<double>()))});
    }
    if (j.contains("class_extents")) {
      for (const nlohmann::json& e : j.at("class_extents")) {
        map_.class_extents.push_back(
            {.bottom_m = e.at("bottom_m").get<double>(), .top_m = e.at("top_m").get<double>()});
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(Problem{.file = map_file.string(),
                             .expected = std::string("malformed map.json: ") + e.what()});
  }
  const std::string map_invalid = map_.Validate();
  if (!map_invalid.empty()) {
    throw InputError(Problem{.file = map_file.string(), .expected = map_invalid});
  }

  // groundtruth.txt (TUM)
  const fs::path gt_file = dir / "groundtruth.txt";
  std::vector<double> v;
  for (const auto& [number, line] : DataLines(ReadText(gt_file))) {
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
    ground_truth_.push_back(StampedPose{
        .timestamp = v[0], .T_world_robot = {v[1], v[2], WrapAngle(2.0 * std::atan2(v[6], v[7]))}});
  }
  if (static_cast<int>(ground_truth_.size()) != meta_.num_frames) {
    throw InputError(Problem{.file = gt_file.string(),
                             .value = std::to_string(ground_truth_.size()) + " poses",
                             .expected = "expected one pose per frame: meta.json says " +
                                         std::to_string(meta_.num_frames) + " frames"});
  }

  // odometry.txt
  const fs::path odo_file = dir / "odometry.txt";
  for (const auto& [number, line] : DataLines(ReadText(odo_file))) {
    if (!ParseNumbers(line, 3, v)) {
      throw InputError(Problem{.file = odo_file.string(),
                               .line = number,
                               .value = line,
                               .expected = "expected 3 finite numbers: timestamp v w"});
    }
    odometry_.push_back(OdometrySample{.timestamp = v[0], .v = v[1], .w = v[2]});
  }

  // Every frame file, so a dataset with holes (an unmerged shard) is rejected up front.
  std::vector<Problem> missing;
  for (int i = 0; i < meta_.num_frames; ++i) {
    for (const std::string& f : DatasetFrameFiles(meta_, i)) {
      if (!fs::exists(dir / f)) {
        missing.push_back(Problem{.file = (dir / f).string(),
                                  .expected = "missing: frame " + std::to_string(i) + " of " +
                                              std::to_string(meta_.num_frames) +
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

std::vector<OdometrySample> DatasetReader::OdometryOfFrame(int index) const {
  const double end = ground_truth_.at(index).timestamp;
  const double begin = index > 0 ? ground_truth_.at(index - 1).timestamp : -INFINITY;
  // groundtruth.txt keeps 6 decimals of the time, as odometry.txt does, so compare with half
  // a microsecond of slack.
  constexpr double kSlack = 5e-7;
  std::vector<OdometrySample> readings;
  for (const OdometrySample& s : odometry_) {
    if (s.timestamp > begin + kSlack && s.timestamp <= end + kSlack) readings.push_back(s);
  }
  return readings;
}

DatasetFrame DatasetReader::ReadFrame(int index) const {
  if (index < 0 || index >= meta_.num_frames) {
    throw std::out_of_range("DatasetReader::ReadFrame(" + std::to_string(index) + "): " +
                            dir_.string() + " has " + std::to_string(meta_.num_frames) + " frames");
  }
  const std::vector<std::string> files = DatasetFrameFiles(meta_, index);
  DatasetFrame frame;
  frame.index = index;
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
  frame.annotations = AnnotationsFromJson(ReadText(dir_ / files[4]), (dir_ / files[4]).string());
  for (size_t i = 0; i < meta_.lasers.size(); ++i) {
    frame.scans.push_back(ReadLaserScanPcd(dir_ / files[5 + i]));
  }
  return frame;
}

}  // namespace semloc

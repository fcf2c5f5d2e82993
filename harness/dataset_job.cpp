#include "harness/dataset_job.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <sstream>
#include <system_error>
#include <variant>

#include "core/dataset.h"
#include "core/error.h"
#include "core/random.h"
#include "sim/degradation.h"
#include "sim/laser.h"
#include "sim/odometry.h"
#include "sim/robot.h"
#include "sim/settling.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

// `out` without a trailing separator, so that its filename() names the folder.
fs::path NormalizedOut(const fs::path& out) {
  fs::path p = fs::absolute(out).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

// Refuses a file or a non-empty folder unless `force`; changes nothing.
void CheckOutputFolder(const fs::path& out, const std::string& shown, bool force) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) {
    throw InputError(Problem{.key = "--out",
                             .value = shown,
                             .expected = "is a file: expected a folder to create (or an empty "
                                         "one)"});
  }
  if (force) return;
  const auto entries = std::distance(fs::directory_iterator(out, ec), fs::directory_iterator());
  if (entries > 0) {
    throw InputError(Problem{.key = "--out",
                             .value = shown,
                             .expected = "folder is not empty (" + std::to_string(entries) +
                                         " entries): expected a new or empty folder; pass "
                                         "--force to replace it"});
  }
}

// The true pose at `t` seconds along the path: each odometry interval is a pure drive or a
// pure turn, which PredictMotion integrates exactly. Past the end the robot stands still.
Pose2 PoseAtTime(const sim::RobotPath& path, double t) {
  const auto& odo = path.odometry;
  if (t <= odo.front().timestamp) return path.odometry_poses.front();
  if (t >= odo.back().timestamp) return path.odometry_poses.back();
  const auto it = std::lower_bound(
      odo.begin(), odo.end(), t, [](const OdometrySample& s, double v) { return s.timestamp < v; });
  const size_t k = static_cast<size_t>(it - odo.begin());  // odo[k-1].t < t <= odo[k].t
  return PredictMotion(path.odometry_poses[k - 1], odo[k].v, odo[k].w, t - odo[k - 1].timestamp);
}

// What the camera does during the frame's exposure (sim/degradation.h).
sim::CameraMotion CameraMotionAtFrame(const sim::RobotPath& path, const sim::RobotFrame& frame) {
  const size_t next = std::min(frame.odometry_index + 1, path.odometry.size() - 1);
  return sim::CameraMotion{.linear_speed = path.odometry[next].v,
                           .motion_bearing = 0.0,
                           .angular_speed = path.odometry[next].w};
}

double ScanDuration(const LaserModel& model) {
  return std::visit([](const auto& m) { return m.ScanDuration(); }, model);
}

std::uintmax_t FolderBytes(const fs::path& dir) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) bytes += entry.file_size();
  }
  return bytes;
}

// The options as meta.json records them (every field, so a reader sees what "off" meant).
std::vector<std::pair<std::string, double>> DegradationEntries(const DegradationModel& o) {
  if (o.IsIdentity()) return {};
  return {{"exposure_time_s", o.exposure_time_s},
          {"max_motion_blur_px", o.max_motion_blur_px},
          {"gaussian_sigma", o.gaussian_sigma},
          {"shot_noise_scale", o.shot_noise_scale},
          {"exposure_gain", o.exposure_gain},
          {"exposure_ev", o.exposure_ev},
          {"gamma", o.gamma},
          {"downsample_factor", o.downsample_factor},
          {"lighting_variation", o.lighting_variation},
          {"lighting_cycles", static_cast<double>(o.lighting_cycles)}};
}

// Removes the temporary folder unless released (the run completed and renamed it).
class PartialFolder {
 public:
  explicit PartialFolder(fs::path path) : path_(std::move(path)) {}
  ~PartialFolder() {
    if (!released_) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  PartialFolder(const PartialFolder&) = delete;
  PartialFolder& operator=(const PartialFolder&) = delete;
  const fs::path& path() const { return path_; }
  void Release() { released_ = true; }

 private:
  fs::path path_;
  bool released_ = false;
};

}  // namespace

std::string DatasetJobOptions::Validate() const {
  std::ostringstream errors;
  if (num_frames < 0) {
    errors << "DatasetJobOptions.num_frames = " << num_frames << ": must be >= 0 (0 = all)\n";
  }
  if (shard_count < 1) {
    errors << "DatasetJobOptions.shard_count = " << shard_count << ": must be >= 1\n";
  }
  if (shard_index < 0 || shard_index >= std::max(shard_count, 1)) {
    errors << "DatasetJobOptions.shard_index = " << shard_index << ": must be in [0, "
           << shard_count << ")\n";
  }
  if (width && *width <= 0) errors << "DatasetJobOptions.width = " << *width << ": must be > 0\n";
  if (height && *height <= 0) {
    errors << "DatasetJobOptions.height = " << *height << ": must be > 0\n";
  }
  std::string text = errors.str();
  if (!text.empty()) text.pop_back();
  return text;
}

std::pair<int, int> ParseShard(const std::string& text, const std::string& flag) {
  int index = -1;
  int count = 0;
  char slash = 0;
  std::istringstream in(text);
  std::string rest;
  const bool parsed =
      static_cast<bool>(in >> index >> slash >> count) && slash == '/' && !(in >> rest);
  if (!parsed || count < 1 || index < 0 || index >= count) {
    throw InputError(Problem{.key = flag,
                             .value = text,
                             .expected = "expected I/N with whole numbers 0 <= I < N, e.g. 0/2 "
                                         "for the first of two shards"});
  }
  return {index, count};
}

DatasetJobSummary RunDatasetJob(const scenes::SceneDescription& input_scene, const fs::path& out,
                                const DatasetJobOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  ThrowIfInvalid(options.Validate());
  const fs::path dir = NormalizedOut(out);
  CheckOutputFolder(dir, out.string(), options.force);

  // Settled clutter becomes part of the scene (and of scene.yaml and map.json).
  scenes::SceneDescription scene = input_scene;
  DatasetJobSummary summary;
  if (!scene.clutter.empty()) {
    std::mt19937_64 rng(DeriveSeed(options.seed, streams::kSettling));
    scene = sim::SettleClutter(scene, sim::SettlingOptions{}, rng).scene;
    summary.settled_clutter = true;
  }

  const sim::RobotPath path = sim::DriveTrajectory(scene);
  const int available = static_cast<int>(path.frames.size());
  if (options.num_frames > available) {
    throw InputError(Problem{.key = "--frames",
                             .value = std::to_string(options.num_frames),
                             .expected = "expected at most " + std::to_string(available) +
                                         ": the trajectory of " + scene.name + " has " +
                                         std::to_string(available) + " frames"});
  }
  const int num_frames = options.num_frames > 0 ? options.num_frames : available;

  PanoramaCamera camera = scene.sensors.panorama;
  if (options.width) camera.width = *options.width;
  if (options.height) camera.height = *options.height;
  ThrowIfInvalid(camera.Validate(), "panorama");

  DatasetMeta meta;
  meta.scene_name = scene.name;
  meta.seed = options.seed;
  meta.num_frames = num_frames;
  meta.semloc_version = options.semloc_version;
  meta.camera = camera;
  meta.camera_height = scene.robot.camera_height_m;
  const auto& sensors = scene.sensors;
  meta.lasers = DatasetLasersOf(sensors.laser_2d ? &*sensors.laser_2d : nullptr,
                                sensors.laser_3d ? &*sensors.laser_3d : nullptr,
                                sensors.tilting_laser ? &*sensors.tilting_laser : nullptr);
  meta.odometry = scene.robot.odometry;
  const DegradationModel degradation = options.degrade ? scene.degradations : DegradationModel{};
  ThrowIfInvalid(degradation.Validate(), "degradations");
  meta.degradation = DegradationEntries(degradation);
  summary.degraded = !degradation.IsIdentity();
  ThrowIfInvalid(meta.Validate());

  // Odometry up to the last frame, noise drawn in reading order from its own stream: the
  // readings of a shorter run are a prefix of a longer one's.
  const size_t last_reading = path.frames[num_frames - 1].odometry_index;
  const std::vector<OdometrySample> truth(path.odometry.begin(),
                                          path.odometry.begin() + last_reading + 1);
  std::mt19937_64 odometry_rng(DeriveSeed(options.seed, streams::kOdometry));
  const std::vector<OdometrySample> measured =
      sim::MeasureOdometry(truth, scene.robot.odometry, odometry_rng);

  std::vector<StampedPose> ground_truth;
  for (int i = 0; i < num_frames; ++i) {
    ground_truth.push_back({path.frames[i].timestamp, path.frames[i].T_world_robot});
  }

  // The pid keeps concurrent shards writing into one parent folder apart.
  PartialFolder partial(dir.parent_path() /
                        (dir.filename().string() + ".partial-" + std::to_string(::getpid())));
  fs::remove_all(partial.path());
  fs::create_directories(partial.path());

  sim::Simulator simulator(scene);
  WriteDatasetCommonFiles(partial.path(), meta, scenes::SceneToYaml(scene), simulator.object_map(),
                          ground_truth, measured);
  std::unique_ptr<sim::LaserScanner> scanner;
  if (!meta.lasers.empty()) scanner = std::make_unique<sim::LaserScanner>(simulator.world());

  int to_write = 0;
  for (int i = options.shard_index; i < num_frames; i += options.shard_count) ++to_write;
  for (int i = options.shard_index; i < num_frames; i += options.shard_count) {
    const sim::RobotFrame& robot_frame = path.frames[i];
    std::mt19937_64 rng(DeriveSeed(options.seed, streams::kFrame, i));

    sim::RenderedFrame rendered = simulator.Render(robot_frame.T_world_robot, camera);
    DatasetFrame frame;
    frame.index = i;
    frame.timestamp = robot_frame.timestamp;
    frame.T_world_robot = robot_frame.T_world_robot;
    // Lasers first, then degradations, always in this order: the frame's stream is then the
    // same whatever else the run does.
    for (const DatasetLaser& laser : meta.lasers) {
      const Pose2 end = PoseAtTime(path, robot_frame.timestamp + ScanDuration(laser.model));
      frame.scans.push_back(std::visit(
          [&](const auto& model) {
            return scanner->Scan(model, robot_frame.T_world_robot, end, rng);
          },
          laser.model));
    }
    // Motion blur follows the true speeds the robot holds right after the frame (the exposure
    // starts at the frame); identity options draw nothing.
    sim::ApplyDegradations(degradation, CameraMotionAtFrame(path, robot_frame), rng,
                           rendered.panorama);
    frame.panorama = std::move(rendered.panorama);
    frame.annotations = std::move(rendered.annotations);
    WriteDatasetFrame(partial.path(), meta, frame);
    ++summary.frames_written;
    if (options.progress) options.progress(summary.frames_written, to_write);
  }

  // meta.json last, then the rename: until both happened there is no dataset at `dir`.
  WriteDatasetMeta(partial.path(), meta);
  summary.bytes = FolderBytes(partial.path());
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    // Only reached when empty or forced: move the old folder aside first so that `dir` is
    // never missing a dataset that was there unless the new one is complete.
    const fs::path old =
        dir.parent_path() / (dir.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(old);
    fs::rename(dir, old);
    fs::rename(partial.path(), dir);
    partial.Release();
    fs::remove_all(old);
  } else {
    fs::rename(partial.path(), dir);
    partial.Release();
  }

  summary.dir = dir;
  summary.frames_total = num_frames;
  summary.shard_index = options.shard_index;
  summary.shard_count = options.shard_count;
  for (const DatasetLaser& laser : meta.lasers) summary.laser_folders.push_back(laser.folder);
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return summary;
}

}  // namespace semloc::harness

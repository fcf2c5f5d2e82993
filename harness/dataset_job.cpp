#include "harness/dataset_job.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>

#include "core/coco.h"
#include "core/dataset.h"
#include "core/error.h"
#include "depth/registration.h"
#include "harness/internal/output_folder.h"
#include "harness/internal/serial_worker.h"
#include "sim/degradation.h"
#include "sim/episode.h"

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

// The frame's tilting sweep registered into its camera image (depth/registration.h): z-depth at
// the pixels points land on, NaN elsewhere. The sweep starts at the frame, as the image does.
void AddLaserDepth(const DatasetMeta& meta, Frame& frame) {
  size_t tilting = 0;
  while (tilting < meta.lasers.size() &&
         !std::holds_alternative<TiltingLaserModel>(meta.lasers[tilting].model)) {
    ++tilting;
  }
  CameraFrame& camera = *frame.camera;
  const depth::SparseDepth sparse =
      depth::RegisterScan(
          frame.scans.at(tilting),
          depth::StandingGeometry(*meta.camera_sensor, frame.T_world_robot,
                                  DepthFromRange(camera.image.camera, camera.image.range)))
          .depth;
  camera.laser_depth_m =
      ImageF32(sparse.width, sparse.height, 1, std::numeric_limits<float>::quiet_NaN());
  for (size_t m = 0; m < sparse.pixels.size(); ++m) {
    camera.laser_depth_m.data[static_cast<size_t>(sparse.pixels[m])] = sparse.depth_m[m];
  }
}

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
  if (coco && shard_count > 1) {
    errors << "DatasetJobOptions.coco (--coco) with shard_count = " << shard_count
           << " (--shard): the COCO file covers the whole dataset; write it without shards\n";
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

DatasetJobSummary RunDatasetJob(const scenes::SceneDescription& scene, const fs::path& out,
                                const DatasetJobOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  ThrowIfInvalid(options.Validate());
  const fs::path dir = NormalizedOut(out);
  CheckOutputFolder(dir, out.string(), options.force);
  // One pass along the trajectory at most (an episode would wrap around a closed one).
  const int available = static_cast<int>(scene.TrajectoryFramePoses().size());
  if (scene.trajectory && options.num_frames > available) {
    throw InputError(Problem{.key = "--frames",
                             .value = std::to_string(options.num_frames),
                             .expected = "expected at most " + std::to_string(available) +
                                         ": the trajectory of " + scene.name + " has " +
                                         std::to_string(available) + " frames"});
  }

  sim::Episode episode(scene, sim::EpisodeOptions{.num_steps = options.num_frames,
                                                  .seed = options.seed,
                                                  .width = options.width,
                                                  .height = options.height,
                                                  .degrade = options.degrade,
                                                  .render_camera = options.camera});
  const int num_frames = episode.num_frames();
  DatasetJobSummary summary;
  summary.settled_clutter = episode.settled_clutter();

  DatasetMeta meta;
  meta.scene_name = episode.scene().name;
  meta.seed = options.seed;
  meta.num_frames = num_frames;
  meta.semloc_version = options.semloc_version;
  meta.camera = episode.camera();
  meta.camera_height = episode.camera_height_m();
  meta.lasers = episode.lasers();
  const scenes::SceneDescription& settled = episode.scene();
  meta.odometry = settled.robot.odometry;
  const DegradationModel degradation = options.degrade ? settled.degradations : DegradationModel{};
  meta.degradation = DegradationEntries(degradation);
  summary.degraded = !degradation.IsIdentity();
  if (options.camera && settled.sensors.camera) {
    meta.camera_sensor = settled.sensors.camera;
    meta.camera_laser_depth = settled.sensors.tilting_laser.has_value();
  }
  ThrowIfInvalid(meta.Validate());

  // The pid keeps concurrent shards writing into one parent folder apart.
  internal::PartialFolder partial(dir);
  WriteDatasetCommonFiles(partial.path(), meta, scenes::SceneToYaml(settled), episode.object_map(),
                          episode.GroundTruth(), episode.OdometryLog());

  int to_write = 0;
  for (int i = options.shard_index; i < num_frames; i += options.shard_count) ++to_write;
  // Frame k is encoded and written on a second thread while frame k + 1 renders on this one
  // (where the simulator's OpenGL context lives). One write in flight bounds the memory, and
  // waiting for it before the next keeps the files' order and passes on its errors.
  std::optional<CocoWriter> coco;
  if (options.coco)
    coco.emplace("semloc dataset of " + meta.scene_name, episode.object_map().class_names);
  internal::SerialWorker writer;
  bool in_flight = false;
  const auto written = [&] {
    writer.Wait();
    in_flight = false;
    ++summary.frames_written;
    if (options.progress) options.progress(summary.frames_written, to_write);
  };
  for (int i = options.shard_index; i < num_frames; i += options.shard_count) {
    Frame frame = episode.FrameAt(i + 1);
    if (meta.camera_laser_depth) AddLaserDepth(meta, frame);
    if (in_flight) written();
    // The COCO objects are collected on the writing thread too, in frame order (one write is
    // in flight at a time).
    in_flight = true;
    // std::function needs a copyable callable: the frame moves into a shared_ptr.
    auto owned = std::make_shared<Frame>(std::move(frame));
    writer.Run([&partial, &meta, &coco, owned] {
      const Frame& f = *owned;
      WriteDatasetFrame(partial.path(), meta, f);
      if (!coco) return;
      const std::string stem = DatasetFrameStem(f.index);
      coco->AddImage("rgb/" + stem + ".png", "panorama", f.index, f.panorama.instance_id,
                     f.panorama.class_id, /*wraps=*/true);
      if (f.camera && meta.camera_sensor) {
        coco->AddImage("camera/rgb/" + stem + ".png", "camera", f.index,
                       f.camera->image.instance_id, f.camera->image.class_id, /*wraps=*/false);
      }
    });
  }
  if (in_flight) written();

  if (coco) {
    coco->Write(partial.path() / "annotations" / "coco.json");
    summary.coco_images = coco->num_images();
    summary.coco_objects = coco->num_objects();
  }
  // meta.json last, then the rename: until both happened there is no dataset at `dir`.
  WriteDatasetMeta(partial.path(), meta);
  summary.bytes = FolderBytes(partial.path());
  // Refused at the start unless empty or forced; another writer may have got there since.
  partial.Publish(dir, options.force, out.string());

  summary.dir = dir;
  summary.camera = meta.camera_sensor.has_value();
  summary.frames_total = num_frames;
  summary.shard_index = options.shard_index;
  summary.shard_count = options.shard_count;
  for (const DatasetLaser& laser : meta.lasers) summary.laser_folders.push_back(laser.folder);
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return summary;
}

}  // namespace semloc::harness

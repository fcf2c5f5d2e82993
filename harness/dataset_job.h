#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenes/scene.h"

namespace semloc::harness {

// Options of RunDatasetJob (`semloc dataset`).
struct DatasetJobOptions {
  // First N frames of the trajectory; 0 = all of them. Must not exceed the frames available.
  int num_frames = 0;
  // Seeds every random draw: settling, odometry noise and, per frame, lasers and degradations
  // (DeriveSeed of core/random.h), so a frame's content does not depend on which other frames a run
  // writes.
  std::uint64_t seed = 1;
  // Shard `shard_index` of `shard_count` writes the frames with index % shard_count ==
  // shard_index, plus every per-dataset file (meta.json, scene.yaml, map.json,
  // groundtruth.txt, odometry.txt), identical in every shard. Copying the shards' folders into
  // one (`cp -r shard0/. shard1/. DIR/`) gives the unsharded dataset byte for byte.
  int shard_index = 0;  // in [0, shard_count).
  int shard_count = 1;  // >= 1.
  // Panorama size overrides (pixels, > 0); the scene's sensors.panorama otherwise.
  std::optional<int> width;
  std::optional<int> height;
  // Replace a non-empty output folder (otherwise refused with InputError, nothing changed).
  bool force = false;
  // Apply the scene's `degradations:` to rgb/ (per-run override; other per-run sensor changes
  // are a five-line scene that includes this one and overrides `sensors:`).
  bool degrade = true;
  // Write the perspective camera's frames to camera/ when the scene has sensors.camera, with
  // the tilting laser registered into them (camera/laser_depth/) when it has one too.
  bool camera = true;
  // Also write annotations/coco.json: the panoramas' (and camera frames') objects in COCO's
  // format (core/coco.h, docs/formats.md). Covers the whole dataset, so not with shards.
  bool coco = false;
  // Written to meta.json.
  std::string semloc_version = "unknown";
  // Called after each frame this shard writes with (frames written, frames this shard
  // writes); the command line draws its progress bar from it. May be empty.
  std::function<void(int, int)> progress;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// What a run wrote.
struct DatasetJobSummary {
  std::filesystem::path dir;
  int frames_written = 0;  // by this shard.
  int frames_total = 0;    // in the dataset (meta.json's frame count).
  int shard_index = 0;
  int shard_count = 1;
  double seconds = 0.0;                    // wall time of the whole run.
  std::uintmax_t bytes = 0;                // size of every file written.
  std::vector<std::string> laser_folders;  // scan folders, e.g. {"scan"}; empty without lasers.
  bool settled_clutter = false;
  bool degraded = false;  // image degradations were applied to rgb/.
  bool camera = false;    // camera/ holds the perspective camera's frames.
  int coco_images = 0;    // images and objects in annotations/coco.json (0 without --coco).
  int coco_objects = 0;
};

// Generates a `semloc-dataset/1` dataset (core/dataset.h) of `scene` into `out`: settles the
// scene's clutter (if any), drives the trajectory (sim/robot.h), and at every frame of the
// shard renders the panorama and its annotations (sim::Simulator), casts the scene's lasers
// (sim::LaserScanner; none if it configures none) from the frame's pose to the pose at the
// end of the sweep, and degrades the image. Odometry is measured with the scene's noise
// (sim/odometry.h) over the path up to the last frame.
//
// Everything goes into a temporary sibling folder `out.partial-<pid>`, which is renamed to
// `out` only once meta.json is written; if the run fails the temporary folder is removed, and
// if it is killed, what remains is that folder without meta.json, which DatasetReader rejects.
//
// Throws InputError (before anything is written) if the options are invalid, `out` is a file
// or a non-empty folder and !force, the scene has no trajectory, or num_frames exceeds the
// trajectory's frames; InputError or std::runtime_error from simulation and I/O.
DatasetJobSummary RunDatasetJob(const scenes::SceneDescription& scene,
                                const std::filesystem::path& out, const DatasetJobOptions& options);

// The shard of "I/N" (`flag` names it in errors). Throws InputError unless 0 <= I < N.
std::pair<int, int> ParseShard(const std::string& text, const std::string& flag = "--shard");

}  // namespace semloc::harness

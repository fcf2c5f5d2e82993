#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/annotations.h"
#include "core/camera_image.h"
#include "core/frame.h"
#include "core/laser_model.h"
#include "core/laser_scan.h"
#include "core/object_map.h"
#include "core/odometry.h"
#include "core/panorama.h"
#include "core/panorama_camera.h"
#include "core/pose2.h"

namespace semloc {

// The `semloc-dataset/1` format (docs/formats.md): what a robot recorded along a path, with exact
// ground truth, as files other tools read.
//
//   DIR/meta.json                 format, scene name, seed, sensor models, frame count, version
//   DIR/scene.yaml                the resolved scene (scenes::SceneToYaml)
//   DIR/map.json                  object map: classes, landmarks (id, class, x, y, z, yaw_deg),
//                                 class extents (bottom_m, top_m)
//   DIR/groundtruth.txt           TUM: timestamp tx ty tz qx qy qz qw, camera pose in W
//   DIR/odometry.txt              timestamp v w (measured, noisy), every reading of the path
//   DIR/rgb/000000.png            8-bit RGB panorama
//   DIR/range/000000.tiff         float32 metres, +inf = no return
//   DIR/class/000000.png          uint16 class id; instance/000000.png uint16 instance id
//   DIR/scan/000000.pcd           laser points in the robot frame (core/pcd_io.h)
//   DIR/annotations/000000.json   landmarks seen from the frame (core/annotations.h)
//
// A scene may carry several lasers. The first of laser_2d, laser_3d, tilting_laser that it
// configures writes scan/; any further ones write scan_3d/ and scan_tilting/ (extra folders,
// named in meta.json). A scene without a laser has no scan folder.
//
// meta.json is written last: a folder without it is not (yet) a dataset, which is how a
// writer that died part-way is told apart from a complete one.

inline constexpr char kDatasetFormat[] = "semloc-dataset/1";

using LaserModel = std::variant<PlanarLaserModel, SpinningLaserModel, TiltingLaserModel>;

// "laser_2d" | "laser_3d" | "tilting_laser": the scene's key of the model's kind.
std::string LaserKind(const LaserModel& model);

// One laser of a dataset and the folder (relative to DIR) holding its scans.
struct DatasetLaser {
  std::string folder;  // "scan", "scan_3d" or "scan_tilting".
  LaserModel model;
};

// The lasers a dataset of a scene with these (optional) models has, in the order above.
std::vector<DatasetLaser> DatasetLasersOf(const PlanarLaserModel* laser_2d,
                                          const SpinningLaserModel* laser_3d,
                                          const TiltingLaserModel* tilting_laser);

// The contents of meta.json. Identical for every shard of one run, so it carries nothing
// about the shard, the host or the time.
struct DatasetMeta {
  std::string scene_name;
  std::uint64_t seed = 0;
  int num_frames = 0;  // >= 1.
  std::string semloc_version;
  PanoramaCamera camera;
  double camera_height = 0.0;  // metres above the floor.
  std::vector<DatasetLaser> lasers;
  OdometryModel odometry;  // the odometer that measured odometry.txt.
  // The image degradations applied to rgb/ (core/degradation_model.h), as (field name, value)
  // in the order the writer gives them; empty when rgb/ holds the undegraded render.
  std::vector<std::pair<std::string, double>> degradation;
  // The perspective camera whose frames are in camera/ (absent: no camera/ folder), and whether
  // camera/laser_depth/ holds the tilting laser registered into them.
  std::optional<CameraSensor> camera_sensor;
  bool camera_laser_depth = false;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// A ground-truth pose at a time (groundtruth.txt line).
struct StampedPose {
  double timestamp = 0.0;  // seconds since the start of the path.
  Pose2 T_world_robot;
};

// "000000": the six-digit stem of frame `index`'s files.
std::string DatasetFrameStem(int index);

// The per-frame file names relative to DIR, e.g. "rgb/000003.png"; scans in meta.lasers order,
// then, with a camera, camera/rgb, camera/range, camera/class, camera/instance,
// camera/annotations and (with laser depth) camera/laser_depth.
std::vector<std::string> DatasetFrameFiles(const DatasetMeta& meta, int index);

// groundtruth.txt text: one TUM line per pose, `timestamp tx ty tz qx qy qz qw` with the
// camera centre (x, y, camera_height) and the rotation about z by yaw (the camera frame has
// the robot frame's axes). Fixed formatting: timestamp with 6 decimals, the rest with 9.
std::string GroundTruthToTum(const std::vector<StampedPose>& poses, double camera_height);
// odometry.txt text: `timestamp v w` per reading, 6 decimals for the time, 9 for v and w.
std::string OdometryToText(const std::vector<OdometrySample>& odometry);
// map.json text (deterministic): {"classes": [...], "landmarks": [{"id", "class", "x", "y",
// "z", "yaw_deg"}]}, plus "class_extents": [{"bottom_m", "top_m"}] (one per class) when the map
// has them.
std::string ObjectMapToJson(const ObjectMap& map);
std::string DatasetMetaToJson(const DatasetMeta& meta);

// Low-level writer. The functions create the folders they need under `dir` and write plain
// files; the harness runs them inside a temporary folder that it renames when complete. Every
// output is byte-identical for identical inputs. Throw InputError for inconsistent inputs
// (meta invalid, frame images not of meta.camera's size, wrong number of scans) and
// std::runtime_error if a file cannot be written.

// scene.yaml, map.json, groundtruth.txt and odometry.txt (not meta.json).
void WriteDatasetCommonFiles(const std::filesystem::path& dir, const DatasetMeta& meta,
                             const std::string& scene_yaml, const ObjectMap& map,
                             const std::vector<StampedPose>& ground_truth,
                             const std::vector<OdometrySample>& odometry);
// The files of one frame (DatasetFrameFiles).
void WriteDatasetFrame(const std::filesystem::path& dir, const DatasetMeta& meta,
                       const Frame& frame);
// meta.json, written last.
void WriteDatasetMeta(const std::filesystem::path& dir, const DatasetMeta& meta);

// Reads a `semloc-dataset/1` folder. The constructor reads meta.json, map.json,
// groundtruth.txt and odometry.txt and checks that every frame file exists, so an incomplete
// dataset is rejected up front; ReadFrame then loads one frame's images, scans and
// annotations. Every error is an InputError naming the file (and line or key) and what was
// expected: missing or malformed meta.json, unknown format, frame count not matching
// groundtruth.txt, a missing or unreadable frame file, images of the wrong size.
class DatasetReader {
 public:
  explicit DatasetReader(const std::filesystem::path& dir);

  const std::filesystem::path& dir() const { return dir_; }
  const DatasetMeta& meta() const { return meta_; }
  int num_frames() const { return meta_.num_frames; }
  const ObjectMap& object_map() const { return map_; }
  // One pose per frame (from groundtruth.txt).
  const std::vector<StampedPose>& ground_truth() const { return ground_truth_; }
  // Every odometry reading, from the start of the path to the last frame.
  const std::vector<OdometrySample>& odometry() const { return odometry_; }
  // The readings after frame index - 1 up to and including frame `index` (timestamps in
  // (t[index-1], t[index]]); for frame 0 the readings up to its timestamp.
  std::vector<OdometrySample> OdometryOfFrame(int index) const;
  // Frame::odometry's readings from frame `from` to frame `to` (from < to): the last reading at
  // or before `from`, which marks the start, then every reading up to and including `to`.
  std::vector<OdometrySample> OdometrySinceFrame(int from, int to) const;
  std::filesystem::path scene_file() const { return dir_ / "scene.yaml"; }

  // Frame `index` in [0, num_frames()), its odometry since frame index - 1 (none for frame 0).
  // Throws InputError naming the file that is missing or malformed, or std::out_of_range for a
  // bad index.
  Frame ReadFrame(int index) const;

 private:
  std::filesystem::path dir_;
  DatasetMeta meta_;
  ObjectMap map_;
  std::vector<StampedPose> ground_truth_;
  std::vector<OdometrySample> odometry_;
};

// Frames first_frame .. first_frame + num_frames - 1 of a dataset as a FrameSource: what a
// replay feeds the closed loop. The first frame carries no odometry (it starts the sequence).
// Keeps a reference to `dataset`, which must outlive it.
class DatasetFrameSource : public FrameSource {
 public:
  // Throws InputError naming the frame range if it does not lie within the dataset.
  DatasetFrameSource(const DatasetReader& dataset, int first_frame, int num_frames);

  std::optional<Frame> Next() override;
  int num_frames() const override { return num_frames_; }
  const PanoramaCamera& camera() const override { return dataset_.meta().camera; }
  double camera_height_m() const override { return dataset_.meta().camera_height; }

 private:
  const DatasetReader& dataset_;
  int first_frame_ = 0;
  int num_frames_ = 0;
  int next_ = 0;
};

}  // namespace semloc

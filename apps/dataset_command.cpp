#include <iomanip>
#include <tuple>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "harness/dataset_job.h"
#include "harness/scene_file.h"

namespace semloc::cli {
namespace {

class DatasetCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "dataset",
        "Record a semloc-dataset/1 dataset along the scene's trajectory: panoramas, laser scans, "
        "odometry, ground truth. Written into DIR.partial-PID and renamed to DIR when complete. "
        "Shards write frames with index % N == I plus identical per-dataset files into their own "
        "DIR; copying the shard folders into one (cp -r A/. B/. DIR/) gives the unsharded dataset "
        "byte for byte");
    sub->add_option("SCENE", scene_, "semloc-scene/1 YAML file")->required();
    sub->add_option("--out", out_, "output folder; must be missing or empty unless --force")
        ->required();
    sub->add_option("--frames", frames_, "first N frames of the trajectory (default: all)")
        ->check_positive();
    sub->add_option("--seed", options_.seed,
                    "seeds every random draw (odometry, laser noise, settling, degradations)")
        ->capture_default_str();
    sub->add_option("--shard", shard_, "I/N: write only frames with index % N == I (0 <= I < N)");
    sub->add_option("--width", options_.width, "panorama width in pixels (default: scene)")
        ->check_positive();
    sub->add_option("--height", options_.height, "panorama height in pixels (default: scene)")
        ->check_positive();
    sub->add_flag("--force", options_.force, "replace a non-empty output folder");
    sub->add_flag("--no-degrade", no_degrade_,
                  "skip the scene's image degradations (rgb/ as rendered)");
    sub->add_flag("--no-camera", no_camera_,
                  "skip the perspective camera's frames (camera/) of a scene with sensors.camera");
    sub->add_flag("--coco", options_.coco,
                  "also write annotations/coco.json: boxes and RLE masks of every image in COCO's "
                  "format (not with --shard)");
    sub->add_option("--set", overrides_,
                    "KEY=VALUE: override a scene key for this run (repeatable), e.g. "
                    "sensors.laser_2d.noise.range_sigma=0.02");
    return sub;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    options_.num_frames = frames_.value_or(0);
    if (shard_) std::tie(options_.shard_index, options_.shard_count) = harness::ParseShard(*shard_);
    options_.degrade = !no_degrade_;
    options_.camera = !no_camera_;
    options_.semloc_version = SEMLOC_VERSION;
    options_.progress = ProgressBar(err, "frames");
    const scenes::SceneDescription scene = harness::LoadSceneFile(scene_, overrides_).scene;
    const harness::DatasetJobSummary s = harness::RunDatasetJob(scene, out_, options_);
    out << "wrote " << s.dir.string() << ": " << s.frames_written << " of " << s.frames_total
        << " frames";
    if (s.shard_count > 1) out << " (shard " << s.shard_index << "/" << s.shard_count << ")";
    out << " of " << scene.name << " in " << std::fixed << std::setprecision(1) << s.seconds
        << " s, " << std::setprecision(1) << static_cast<double>(s.bytes) / 1e6 << " MB; lasers: ";
    if (s.laser_folders.empty()) out << "none";
    for (size_t i = 0; i < s.laser_folders.size(); ++i) {
      out << (i ? ", " : "") << s.laser_folders[i];
    }
    out << (s.camera ? "; camera frames" : "") << (s.settled_clutter ? "; clutter settled" : "")
        << (s.coco_images > 0 ? "; COCO: " + std::to_string(s.coco_objects) + " objects in " +
                                    std::to_string(s.coco_images) + " images"
                              : std::string())
        << (s.degraded ? "; images degraded" : "; images not degraded") << "\n";
    return kExitOk;
  }

 private:
  std::string scene_;
  std::string out_;
  std::optional<int> frames_;
  std::optional<std::string> shard_;
  bool no_degrade_ = false;
  bool no_camera_ = false;
  std::vector<std::string> overrides_;
  harness::DatasetJobOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeDatasetCommand() { return std::make_unique<DatasetCommand>(); }

}  // namespace semloc::cli

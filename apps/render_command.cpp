#include <iomanip>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "harness/render_job.h"

namespace semloc::cli {
namespace {

class RenderCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "render",
        "Render a 360-degree panorama (rgb, range, class, instance) and its ground truth");
    sub->add_option("SCENE", scene_, "semloc-scene/1 YAML file")->required();
    sub->add_option("--pose", pose_,
                    "X,Y,YAW_DEG robot pose in the world (metres, degrees); default: the "
                    "scene's start pose");
    sub->add_option("--width", options_.width, "panorama width in pixels (default: scene)")
        ->check_positive();
    sub->add_option("--height", options_.height, "panorama height in pixels (default: scene)")
        ->check_positive();
    sub->add_option("--model", model_,
                    "cylindrical | equirectangular (default: scene, else cylindrical)");
    sub->add_option("--out", out_, "output folder (created if missing)")->required();
    sub->add_option("--set", options_.overrides,
                    "KEY=VALUE: override a scene key for this run (repeatable), e.g. "
                    "lighting.ambient=0.3");
    return sub;
  }

  int Execute(std::ostream& out, std::ostream&) override {
    options_.scene = scene_;
    options_.out = out_;
    if (pose_) options_.pose = ParsePose(*pose_, "--pose");
    if (model_) options_.model = ParsePanoramaModel(*model_, "--model");
    harness::RenderJobSummary s;
    try {
      s = harness::RunRenderJob(options_);
    } catch (const InputError& e) {
      RethrowNamingFlags(e, {{"RenderJobOptions.pose", "--pose"},
                             {"RenderJobOptions.out", "--out"},
                             {"RenderJobOptions.width", "--width"},
                             {"RenderJobOptions.height", "--height"}});
    }
    out << "rendered " << s.scene_name << " at " << s.pose.ToString() << " as a " << s.camera.width
        << "x" << s.camera.height << " " << ToString(s.camera.model) << " panorama in "
        << std::fixed << std::setprecision(0) << s.ms << " ms; " << s.visible_landmarks << " of "
        << s.landmarks << " landmarks visible\n"
        << "wrote " << (s.dir / "rgb.png").string() << ", range.tiff, class.png, instance.png, "
        << "annotations.json\n";
    return kExitOk;
  }

 private:
  std::string scene_;
  std::string out_;
  std::optional<std::string> pose_;
  std::optional<std::string> model_;
  harness::RenderJobOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeRenderCommand() { return std::make_unique<RenderCommand>(); }

}  // namespace semloc::cli

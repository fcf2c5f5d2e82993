#include <cmath>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "harness/scene_file.h"
#include "harness/templates.h"

namespace semloc::cli {
namespace {

class TemplatesCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "templates", "Cut one exemplar per landmark class from rendered views (seed 000 V-A)");
    sub->add_option("SCENE", scene_, "semloc-scene/1 YAML file")->required();
    sub->add_option("--out", out_, "output folder for <class>.png")->required();
    sub->add_option("--distance", distance_m_,
                    "metres in front of the instance the view is rendered from (default: the "
                    "scene's detector settings, else 14)");
    return sub;
  }

  int Execute(std::ostream& out, std::ostream&) override {
    const harness::SceneFile file = harness::LoadSceneFile(scene_);
    harness::TemplateCutOptions options = file.detector_settings.cut;
    if (distance_m_) options.distance_m = *distance_m_;
    ThrowIfAny(
        ProblemsNamingFlags(options.Validate(), {{"TemplateCutOptions.distance_m", "--distance"}}));
    const auto templates = harness::CutTemplates(file.scene, file.scene.sensors.panorama, options);
    harness::WriteTemplates(templates, out_);
    out << "wrote " << templates.size() << " templates of " << file.scene.name << " to " << out_
        << ":";
    for (const auto& t : templates) {
      out << " " << t.class_name << ".png (" << t.image.width << "x" << t.image.height << ")";
    }
    out << "\n";
    return kExitOk;
  }

 private:
  std::string scene_;
  std::string out_;
  std::optional<double> distance_m_;
};

}  // namespace

std::unique_ptr<Command> MakeTemplatesCommand() { return std::make_unique<TemplatesCommand>(); }

}  // namespace semloc::cli

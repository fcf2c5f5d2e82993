#include "apps/cli.h"
#include "apps/command.h"
#include "harness/validate_job.h"

namespace semloc::cli {
namespace {

class ValidateCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "validate",
        "Check a scene file, its includes, meshes and detector settings; print a summary");
    sub->add_option("SCENE", scene_, "semloc-scene/1 YAML file")->required();
    return sub;
  }

  int Execute(std::ostream& out, std::ostream&) override {
    out << harness::SceneSummaryText(harness::ValidateSceneFile(scene_), scene_);
    return kExitOk;
  }

 private:
  std::string scene_;
};

}  // namespace

std::unique_ptr<Command> MakeValidateCommand() { return std::make_unique<ValidateCommand>(); }

}  // namespace semloc::cli

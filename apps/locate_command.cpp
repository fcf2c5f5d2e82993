#include <iomanip>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "core/angles.h"
#include "harness/locate_job.h"

namespace semloc::cli {
namespace {

class LocateCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "locate",
        "Localize from one panorama (seed 001): render at --pose, recognize objects, grid-search "
        "the pose; print estimate.json and with --out write it with locate.png");
    sub->add_option("SCENE", scene_, "semloc-scene/1 YAML file")->required();
    sub->add_option("--pose", pose_, "X,Y,YAW_DEG true robot pose (metres, degrees)")->required();
    sub->add_option("--detector", options_.detector, "features | oracle")->capture_default_str();
    sub->add_option("--db", db_,
                    "object database (semloc features train); default: train for the scene, "
                    "cached under $SEMLOC_CACHE_DIR or ~/.cache/semloc");
    sub->add_option("--extractor", extractor_, "grif | sift, when training (default grif)");
    sub->add_option("--seed", options_.seed, "seeds the degradations and the oracle's errors")
        ->capture_default_str();
    sub->add_flag("--no-degrade", no_degrade_, "skip the scene's image degradations");
    sub->add_option("--out", out_, "output folder for estimate.json and locate.png (created)");
    sub->add_option("--set", options_.overrides, "KEY=VALUE: override a scene key (repeatable)");
    return sub;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    std::vector<Problem> problems;
    options_.scene = scene_;
    try {
      options_.pose = ParsePose(pose_, "--pose");
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
    if (db_) options_.database.file = *db_;
    if (extractor_) {
      try {
        options_.database.extractor = recognition::ParseExtractorKind(*extractor_, "--extractor");
      } catch (const InputError& e) {
        problems.insert(problems.end(), e.problems().begin(), e.problems().end());
      }
    }
    options_.degrade = !no_degrade_;
    if (out_) options_.out = *out_;
    options_.database.cache_dir = harness::DefaultFeatureCacheDir();
    options_.database.progress = ProgressBar(err, "training views");
    const std::map<std::string, std::string> flags = {{"LocateJobOptions.detector", "--detector"},
                                                      {"LocateJobOptions.database.file", "--db"},
                                                      {"LocateJobOptions.pose", "--pose"}};
    auto validation = ProblemsNamingFlags(options_.Validate(), flags);
    problems.insert(problems.end(), validation.begin(), validation.end());
    ThrowIfAny(std::move(problems));
    harness::LocateSummary s;
    try {
      s = harness::RunLocateJob(options_);
    } catch (const InputError& e) {
      RethrowNamingFlags(e, flags);
    }
    out << harness::EstimateJson(s);
    return kExitOk;
  }

 private:
  std::string scene_;
  std::string pose_;
  std::optional<std::string> db_;
  std::optional<std::string> extractor_;
  std::optional<std::string> out_;
  bool no_degrade_ = false;
  harness::LocateJobOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeLocateCommand() { return std::make_unique<LocateCommand>(); }

}  // namespace semloc::cli

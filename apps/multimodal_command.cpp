#include <iomanip>
#include <map>
#include <string>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "core/error.h"
#include "harness/multimodal_eval.h"
#include "harness/multimodal_train.h"

namespace semloc::cli {
namespace {

// The flags eval and train share: the data, the detectors and the evaluation's settings.
struct SharedFlags {
  std::string scene;
  std::string out;
  int views = 420;
  int views_per_scene = 10;
  std::vector<std::string> classes;
  std::string search = "exact";
  harness::MultimodalEvalOptions options;

  void Register(FlagSet* sub, bool folds) {
    sub->add_option("SCENE", scene,
                    "the office: semloc-scene/1 YAML file with sensors.camera and "
                    "sensors.tilting_laser (default: scenes/office.yaml)");
    sub->add_option("--views", views,
                    "evaluated views: generated scenes x --views-per-scene (seed 002: 420)")
        ->capture_default_str();
    sub->add_option("--views-per-scene", views_per_scene, "views of each generated scene")
        ->capture_default_str();
    sub->add_option("--seed", options.views.seed,
                    "seeds the clutter scenes, the views, the lasers and the training windows")
        ->capture_default_str();
    if (folds) {
      sub->add_option("--folds", options.folds, "k-fold cross-validation over the evaluated scenes")
          ->capture_default_str();
    }
    sub->add_option("--detector-scenes", options.detector_scenes,
                    "other scenes of the generator whose views train the image-only detectors")
        ->capture_default_str();
    sub->add_option("--negatives", options.negatives,
                    "negative training windows per class (seed 002: 20,000)")
        ->capture_default_str();
    sub->add_option("--search", search,
                    "exact | cascade | calibrated: how the image-only detectors search a view "
                    "(cascade: drops windows by the training positives' rejection trace, "
                    "fastest; calibrated: by a trace lowered to the windows found on objects in "
                    "the detector views)")
        ->capture_default_str();
    sub->add_option("--cascade-slack", options.cascade_slack,
                    "with --search cascade or calibrated: how far below the rejection trace a "
                    "window may fall "
                    "and stay, log-odds")
        ->capture_default_str();
    sub->add_option("--classes", classes,
                    "only these of mug,cup,monitor,clock,door_handle,ski_boot (default: all)")
        ->delimiter(',');
    sub->add_option("--out", out, "output folder (created)")->required();
    sub->add_option("--set", options.overrides, "KEY=VALUE: override a scene key (repeatable)");
  }

  // Fills the options; throws InputError naming every bad flag.
  const std::map<std::string, std::string>& Resolve() {
    static const std::map<std::string, std::string> kFlags = {
        {"MultimodalEvalOptions.folds", "--folds"},
        {"MultimodalEvalOptions.detector_scenes", "--detector-scenes"},
        {"MultimodalEvalOptions.negatives", "--negatives"},
        {"MultimodalEvalOptions.cascade_slack", "--cascade-slack"},
        {"MultimodalEvalOptions.classes", "--classes"},
        {"MultimodalViewOptions.views_per_scene", "--views-per-scene"},
        {"MultimodalViewOptions.scenes", "--views"}};
    std::vector<Problem> problems;
    if (views < 1) {
      problems.push_back(
          {.key = "--views", .value = std::to_string(views), .expected = "must be >= 1"});
    } else if (views_per_scene >= 1 && views % views_per_scene != 0) {
      problems.push_back({.key = "--views",
                          .value = std::to_string(views),
                          .expected = "expected a multiple of --views-per-scene (" +
                                      std::to_string(views_per_scene) + ")"});
    }
    if (search == "exact" || search == "cascade" || search == "calibrated") {
      options.search =
          search == "exact" ? multimodal::DetectSearch::kExact : multimodal::DetectSearch::kCascade;
      options.calibrate_trace = search == "calibrated";
    } else {
      problems.push_back({.key = "--search",
                          .value = search,
                          .expected = "expected exact, cascade or calibrated"});
    }
    options.scene = scene.empty() ? DefaultOffice() : std::filesystem::path(scene);
    options.out = out;
    options.classes = classes;
    options.views.views_per_scene = views_per_scene;
    options.views.scenes = views_per_scene >= 1 ? std::max(1, views / views_per_scene) : 1;
    std::vector<Problem> invalid = ProblemsNamingFlags(options.Validate(), kFlags);
    problems.insert(problems.end(), invalid.begin(), invalid.end());
    ThrowIfAny(problems);
    return kFlags;
  }

  static std::filesystem::path DefaultOffice() {
    return DefaultScene().parent_path() / "office.yaml";
  }
};

class MultimodalCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* multimodal = app.add_subcommand(
        "multimodal",
        "Seed 002's multi-modal object detector: image-only GentleBoost detectors with 3D "
        "features of the super-resolved laser (eq. 12), on generated office clutter scenes");
    eval_flags_ = multimodal->add_subcommand(
        "eval",
        "Generate the clutter scenes, train the image-only detectors, cross-validate every "
        "feature set of Fig. 9 over the scenes; write max_f1.csv, max_f1.md, max_f1_folds.csv, "
        "pr.csv, pr_curves.png and summary.json");
    eval_.Register(eval_flags_, true);
    train_flags_ = multimodal->add_subcommand(
        "train",
        "Train the image-only detectors and the multi-modal models on all generated scenes and "
        "write them as a model folder (model.json and the detectors)");
    train_.Register(train_flags_, false);
    return multimodal;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    if (train_flags_->parsed()) return Train(out, err);
    return Evaluate(out, err);
  }

 private:
  static std::function<void(const std::string&, int, int)> Progress(std::ostream& err) {
    return [&err, bars = std::map<std::string, std::function<void(int, int)>>()](
               const std::string& stage, int done, int total) mutable {
      auto bar = bars.find(stage);
      if (bar == bars.end()) bar = bars.emplace(stage, ProgressBar(err, stage)).first;
      if (bar->second) bar->second(done, total);
    };
  }

  int Evaluate(std::ostream& out, std::ostream& err) {
    const auto& flags = eval_.Resolve();
    eval_.options.progress = Progress(err);
    harness::MultimodalEvalSummary s;
    try {
      s = harness::RunMultimodalEval(eval_.options);
    } catch (const InputError& e) {
      RethrowNamingFlags(e, flags);
    }
    out << s.views << " views of " << s.scenes << " scenes (" << s.folds << " folds), detectors "
        << "trained on " << s.detector_views << " other views\n";
    out << harness::MaxF1Markdown(s);
    out << std::fixed << std::setprecision(0) << "per view: super-resolution "
        << s.super_resolution_ms << " ms, image-only detection " << s.detect_ms
        << " ms (all classes), 3D features " << s.features_ms << " ms\n";
    return kExitOk;
  }

  int Train(std::ostream& out, std::ostream& err) {
    const auto& flags = train_.Resolve();
    train_.options.progress = Progress(err);
    harness::MultimodalTrainSummary s;
    try {
      s = harness::RunMultimodalTrain(train_.options);
    } catch (const InputError& e) {
      RethrowNamingFlags(e, flags);
    }
    out << "trained " << s.classes << " classes on " << s.views << " views and " << s.detector_views
        << " detector views: " << (train_.options.out / "model.json").string() << "\n";
    return kExitOk;
  }

  FlagSet* eval_flags_ = nullptr;
  FlagSet* train_flags_ = nullptr;
  SharedFlags eval_, train_;
};

}  // namespace

std::unique_ptr<Command> MakeMultimodalCommand() { return std::make_unique<MultimodalCommand>(); }

}  // namespace semloc::cli

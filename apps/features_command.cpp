#include <iomanip>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "core/error.h"
#include "core/validation.h"
#include "harness/feature_training.h"
#include "harness/features_eval.h"
#include "harness/scene_file.h"

namespace semloc::cli {
namespace {

// `semloc features train`: render the training views and learn a database.
class FeaturesCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* features = app.add_subcommand(
        "features", "Seed 001's object recognizer: train a model database, evaluate it");
    train_ = features->add_subcommand(
        "train",
        "Render labelled views of the scene's objects, learn view-clustered CFCMs and a shared "
        "appearance library, write a semloc-features/2 database");
    train_->add_option("SCENE", scene_, "semloc-scene/1 YAML file")->required();
    train_->add_option("--out", out_, "database file to write")->required();
    train_->add_option("--extractor", extractor_, "grif | sift")->capture_default_str();
    train_
        ->add_option("--classes", options_.views.classes,
                     "only these classes (default: every class with big enough views)")
        ->delimiter(',');
    train_->add_option("--set", overrides_, "KEY=VALUE: override a scene key (repeatable)");

    eval_flags_ = features->add_subcommand(
        "eval",
        "Recognize and localize along the scene's test path (<scene>_test_path.csv): per-object "
        "precision and recall, the recognized-frame rate, grid-localization errors, time per "
        "panorama; writes frames.csv, objects.csv, summary.json and pictures");
    eval_flags_->add_option("SCENE", eval_scene_, "semloc-scene/1 YAML file")->required();
    eval_flags_->add_option("--db", eval_db_,
                            "object database (default: trained for the scene, cached)");
    eval_flags_->add_option("--extractor", eval_extractor_, "grif | sift, when training");
    eval_flags_->add_option("--path", eval_path_,
                            "test path CSV x,y,yaw_deg (default: the scene's)");
    eval_flags_->add_option("--out", eval_out_, "output folder (created)")->required();
    eval_flags_->add_option("--seed", eval_.seed, "seeds the degradations")->capture_default_str();
    eval_flags_->add_flag("--no-degrade", eval_no_degrade_, "skip the scene's image degradations");
    eval_flags_
        ->add_option("--min-inliers", eval_.recognizer.min_inliers,
                     "similarity inliers a recognition needs")
        ->capture_default_str();
    eval_flags_
        ->add_option("--max-word-distance", eval_.recognizer.max_word_distance,
                     "farthest library word a part may vote through (unit descriptors)")
        ->capture_default_str();
    eval_flags_
        ->add_option("--max-tilt-deg", eval_max_tilt_deg_,
                     "largest rotation of a recognized model in the panorama (degrees; the camera "
                     "is upright)")
        ->capture_default_str();
    eval_flags_
        ->add_option("--max-horizon-error-px", eval_.recognizer.max_horizon_error_px,
                     "farthest a recognized model's horizon may lie from the panorama's (pixels, "
                     "plus a fraction of the object's distance from it)")
        ->capture_default_str();
    eval_flags_
        ->add_option("--truncation-deg", eval_truncation_deg_,
                     "grid localizer: the largest bearing residual that counts (degrees)")
        ->capture_default_str();
    eval_flags_
        ->add_option("--range-tolerance", eval_.grid.range_tolerance,
                     "grid localizer: relative range error at which a recognition may still "
                     "take an instance (inf: bearings only, as seed 001)")
        ->capture_default_str();
    eval_flags_->add_option(
        "--set", eval_.overrides,
        "KEY=VALUE: override a scene key (repeatable), e.g. lighting.ambient=0.3");
    return features;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    if (eval_flags_->parsed()) return Evaluate(out, err);
    options_.extractor = recognition::ParseExtractorKind(extractor_, "--extractor");
    options_.progress = ProgressBar(err, "training views");
    const harness::SceneFile file = harness::LoadSceneFile(scene_, overrides_);
    harness::FeatureTrainingResult result;
    try {
      result = harness::TrainFeatureDatabase(file.scene, file.scene.sensors.panorama, options_);
    } catch (const InputError& e) {
      RethrowNamingFlags(e, {{"TrainingViewOptions.classes", "--classes"}});
    }
    recognition::WriteObjectDatabase(result.database, out_);
    const recognition::LearningStats& s = result.database.stats;
    out << "trained " << recognition::ToString(result.database.extractor) << " models of "
        << file.scene.name << " from " << result.views.train.size() << " views ("
        << result.views.held_out.size() << " held out) in " << std::fixed << std::setprecision(1)
        << (result.render_ms + result.learn_ms) / 1000.0 << " s\n"
        << "images " << s.images_before << " -> " << s.images_after << " CFCMs, parts "
        << s.parts_before << " -> " << s.parts_after << " library words (cases 1/2/3: " << s.case1
        << "/" << s.case2 << "/" << s.case3 << ")\n";
    if (!result.views.skipped_classes.empty()) {
      out << "no usable view of:";
      for (const std::string& name : result.views.skipped_classes) out << " " << name;
      out << "\n";
    }
    out << "wrote " << out_ << "\n";
    return kExitOk;
  }

 private:
  int Evaluate(std::ostream& out, std::ostream& err) {
    eval_.scene = eval_scene_;
    eval_.out = eval_out_;
    if (eval_path_) eval_.test_path = *eval_path_;
    if (eval_db_) eval_.database.file = *eval_db_;
    if (eval_extractor_) {
      eval_.database.extractor = recognition::ParseExtractorKind(*eval_extractor_, "--extractor");
    }
    eval_.database.cache_dir = harness::DefaultFeatureCacheDir();
    eval_.database.progress = ProgressBar(err, "training views");
    eval_.degrade = !eval_no_degrade_;
    // Checked here, in the flags' degrees; the options would report radians.
    std::vector<Problem> problems;
    if (!(eval_max_tilt_deg_ >= 0.0 && eval_max_tilt_deg_ <= 180.0)) {
      problems.push_back({.key = "--max-tilt-deg",
                          .value = FormatViolationValue(eval_max_tilt_deg_),
                          .expected = "an angle in [0, 180] (degrees)"});
    }
    if (!(eval_truncation_deg_ > 0.0 && eval_truncation_deg_ <= 180.0)) {
      problems.push_back({.key = "--truncation-deg",
                          .value = FormatViolationValue(eval_truncation_deg_),
                          .expected = "an angle in (0, 180] (degrees)"});
    }
    if (!problems.empty()) throw InputError(std::move(problems));
    eval_.recognizer.max_tilt = DegToRad(eval_max_tilt_deg_);
    eval_.grid.truncation = DegToRad(eval_truncation_deg_);
    eval_.progress = ProgressBar(err, "test panoramas");
    harness::FeaturesEvalSummary s;
    try {
      s = harness::RunFeaturesEval(eval_);
    } catch (const InputError& e) {
      RethrowNamingFlags(e, {{"FeaturesEvalOptions.out", "--out"},
                             {"RecognizerOptions.min_inliers", "--min-inliers"},
                             {"RecognizerOptions.max_word_distance", "--max-word-distance"},
                             {"RecognizerOptions.max_tilt", "--max-tilt-deg"},
                             {"RecognizerOptions.max_horizon_error_px", "--max-horizon-error-px"},
                             {"GridLocalizerOptions.truncation", "--truncation-deg"},
                             {"GridLocalizerOptions.range_tolerance", "--range-tolerance"}});
    }
    out << harness::FeaturesEvalJson(s);
    out << "wrote " << (std::filesystem::path(eval_out_) / "summary.json").string()
        << ", frames.csv, objects.csv, picture_*.png\n";
    return kExitOk;
  }

  FlagSet* eval_flags_ = nullptr;
  std::string eval_scene_;
  std::string eval_out_;
  std::optional<std::string> eval_db_;
  std::optional<std::string> eval_extractor_;
  double eval_max_tilt_deg_ = RadToDeg(recognition::RecognizerOptions{}.max_tilt);
  double eval_truncation_deg_ = RadToDeg(harness::FeaturesEvalOptions{}.grid.truncation);
  std::optional<std::string> eval_path_;
  bool eval_no_degrade_ = false;
  harness::FeaturesEvalOptions eval_;

  FlagSet* train_ = nullptr;
  std::string scene_;
  std::string out_;
  std::string extractor_ = "grif";
  std::vector<std::string> overrides_;
  harness::FeatureTrainingOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeFeaturesCommand() { return std::make_unique<FeaturesCommand>(); }

}  // namespace semloc::cli

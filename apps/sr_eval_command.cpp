#include <iomanip>
#include <map>
#include <string>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "harness/sr_eval.h"

namespace semloc::cli {
namespace {

class SrEvalCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "sr-eval",
        "Seed 002's depth super-resolution: register the tilting laser into camera views, "
        "upsample with the MRF and the classic baselines, and score each against the rendered "
        "depth; write sr_eval.csv, sr_eval_summary.csv, views.csv, summary.json and pictures");
    sub->add_option("SCENE", scene_,
                    "semloc-scene/1 YAML file with sensors.camera, sensors.tilting_laser and a "
                    "trajectory (e.g. scenes/office_cluttered.yaml)")
        ->required();
    sub->add_option("--views", options_.views, "views to score")->capture_default_str();
    sub->add_option("--seed", options_.seed,
                    "picks the viewpoints, the laser noise and the held-out points")
        ->capture_default_str();
    sub->add_option("--out", out_, "output folder (created)")->required();
    sub->add_option("--held-out-fraction", options_.held_out_fraction,
                    "share of each view's laser points kept from the methods and scored")
        ->capture_default_str();
    sub->add_option("--pictures", options_.pictures, "views drawn as pictures")
        ->capture_default_str();
    sub->add_option("--warm-step", options_.warm_step_m,
                    "metres the robot moves after each view for the warm-started MRF (0: skip)")
        ->capture_default_str();
    sub->add_option("--warm-iterations", options_.warm_max_iterations,
                    "iteration cap of the warm-started MRF (0: --max-iterations)")
        ->capture_default_str();
    sub->add_option("--lambda", options_.mrf.lambda_m, "MRF Huber threshold, metres")
        ->capture_default_str();
    sub->add_option("--k", options_.mrf.k, "MRF data weight (eq. 3)")->capture_default_str();
    sub->add_option("--c", options_.mrf.c, "MRF edge weight fall-off on [0, 1] RGB")
        ->capture_default_str();
    sub->add_option("--tolerance", options_.mrf.tolerance,
                    "L-BFGS relative gradient tolerance (early stop)")
        ->capture_default_str();
    sub->add_option("--max-iterations", options_.mrf.max_iterations, "L-BFGS iteration cap")
        ->capture_default_str();
    sub->add_option("--pyramid-levels", options_.mrf.pyramid_levels,
                    "MRFs' coarse-to-fine levels (1 = full resolution only)")
        ->capture_default_str();
    sub->add_option("--history", options_.mrf.history, "L-BFGS correction pairs")
        ->capture_default_str();
    sub->add_option("--start", start_,
                    "linear | nearest | first_order: where the MRF's L-BFGS starts")
        ->capture_default_str();
    sub->add_option("--bilateral-radius", options_.filters.radius_px,
                    "joint bilateral window half-width, pixels")
        ->capture_default_str();
    sub->add_option("--guided-radius", options_.filters.guided_radius_px,
                    "guided filter window half-width, pixels")
        ->capture_default_str();
    sub->add_option("--sigma-colour", options_.filters.sigma_colour,
                    "joint bilateral colour sigma on 0-255 RGB")
        ->capture_default_str();
    sub->add_option("--sigma-space", options_.filters.sigma_space_px,
                    "joint bilateral spatial sigma, pixels")
        ->capture_default_str();
    sub->add_option("--guided-eps", options_.filters.guided_eps,
                    "guided filter regularisation on [0, 1] RGB")
        ->capture_default_str();
    sub->add_option("--set", options_.overrides, "KEY=VALUE: override a scene key (repeatable)");
    return sub;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    options_.scene = scene_;
    options_.out = out_;
    static const std::map<std::string, depth::MrfOptions::Start> kStarts = {
        {"linear", depth::MrfOptions::Start::kLinear},
        {"nearest", depth::MrfOptions::Start::kNearest},
        {"first_order", depth::MrfOptions::Start::kFirstOrder}};
    const auto start = kStarts.find(start_);
    if (start == kStarts.end()) {
      throw InputError(Problem{.key = "--start",
                               .value = start_,
                               .expected = "expected linear, nearest or first_order"});
    }
    options_.mrf.start = start->second;
    options_.progress = ProgressBar(err, "views");
    const std::map<std::string, std::string> flags = {
        {"SrEvalOptions.views", "--views"},
        {"SrEvalOptions.held_out_fraction", "--held-out-fraction"},
        {"SrEvalOptions.pictures", "--pictures"},
        {"SrEvalOptions.warm_step_m", "--warm-step"},
        {"SrEvalOptions.warm_max_iterations", "--warm-iterations"},
        {"MrfOptions.lambda_m", "--lambda"},
        {"MrfOptions.k", "--k"},
        {"MrfOptions.c", "--c"},
        {"MrfOptions.tolerance", "--tolerance"},
        {"MrfOptions.max_iterations", "--max-iterations"},
        {"MrfOptions.pyramid_levels", "--pyramid-levels"},
        {"MrfOptions.history", "--history"},
        {"FilterOptions.radius_px", "--bilateral-radius"},
        {"FilterOptions.guided_radius_px", "--guided-radius"},
        {"FilterOptions.sigma_colour", "--sigma-colour"},
        {"FilterOptions.sigma_space_px", "--sigma-space"},
        {"FilterOptions.guided_eps", "--guided-eps"}};
    ThrowIfAny(ProblemsNamingFlags(options_.Validate(), flags));
    harness::SrEvalSummary s;
    try {
      s = harness::RunSrEval(options_);
    } catch (const InputError& e) {
      RethrowNamingFlags(e, flags);
    }
    out << s.views << " views of " << s.scene_name << ": " << s.scored_pixels << " pixels scored ("
        << s.edge_pixels << " near depth edges, " << s.planar_pixels << " on planes), "
        << s.held_out_points << " held-out laser points\n";
    out << std::left << std::setw(16) << "method" << std::right << std::setw(10) << "rmse_mm"
        << std::setw(10) << "mae_mm" << std::setw(10) << "edge_mm" << std::setw(12) << "held_out_mm"
        << std::setw(12) << "normal_deg" << std::setw(12) << "planar_deg" << std::setw(10)
        << "ms\n";
    for (const harness::SrMethodSummary& m : s.methods) {
      out << std::left << std::setw(16) << m.method << std::right << std::fixed
          << std::setprecision(1) << std::setw(10) << 1e3 * m.rmse_m << std::setw(10)
          << 1e3 * m.mae_m << std::setw(10) << 1e3 * m.edge_rmse_m << std::setw(12)
          << 1e3 * m.held_out_rmse_m << std::setw(12) << m.normal_median_deg << std::setw(12)
          << m.planar_normal_median_deg << std::setw(10) << m.mean_ms << "\n";
    }
    return kExitOk;
  }

 private:
  std::string scene_;
  std::string out_;
  std::string start_ = "first_order";
  harness::SrEvalOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeSrEvalCommand() { return std::make_unique<SrEvalCommand>(); }

}  // namespace semloc::cli

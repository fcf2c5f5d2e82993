#include "harness/sr_eval.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/camera_image.h"
#include "core/error.h"
#include "core/random.h"
#include "core/validation.h"
#include "depth/registration.h"
#include "depth/warm_start.h"
#include "harness/internal/sr_metrics.h"
#include "harness/internal/sr_pictures.h"
#include "harness/internal/timing.h"
#include "harness/scene_file.h"
#include "sim/laser.h"
#include "sim/robot.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace fs = std::filesystem;
using internal::ErrorSums;

std::string SrEvalOptions::Validate() const {
  std::string v;
  const std::string p = "SrEvalOptions";
  RequireFinite(v, views >= 1, p, "views", views, ">= 1");
  RequireFinite(v, held_out_fraction >= 0.0 && held_out_fraction <= 0.9, p, "held_out_fraction",
                held_out_fraction, "in [0, 0.9]");
  RequireFinite(v, min_points > 0, p, "min_points", min_points, "> 0");
  RequireFinite(v, edge_jump_m > 0.0, p, "edge_jump_m", edge_jump_m, "> 0 (metres)");
  RequireFinite(v, edge_jump_fraction >= 0.0, p, "edge_jump_fraction", edge_jump_fraction, ">= 0");
  RequireFinite(v, edge_radius_px >= 0, p, "edge_radius_px", edge_radius_px, ">= 0 (pixels)");
  RequireFinite(v, planar_tolerance_m > 0.0, p, "planar_tolerance_m", planar_tolerance_m,
                "> 0 (metres)");
  RequireFinite(v, pictures >= 0, p, "pictures", pictures, ">= 0");
  RequireFinite(v, warm_step_m >= 0.0, p, "warm_step_m", warm_step_m, ">= 0 (metres)");
  RequireFinite(v, warm_max_iterations >= 0, p, "warm_max_iterations", warm_max_iterations,
                ">= 0 (0: the MRF's cap)");
  if (out.empty()) v += "SrEvalOptions.out is empty: expected an output folder\n";
  return v + mrf.Validate() + diebel_thrun.Validate() + filters.Validate() + normals.Validate();
}

const std::vector<std::string>& SrMethods() {
  static const std::vector<std::string> methods = {"nearest", "linear",       "joint_bilateral",
                                                   "guided",  "diebel_thrun", "mrf"};
  return methods;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct MethodResult {
  ImageF32 depth;
  double ms = 0.0;
  int iterations = 0;
};

MethodResult RunMethod(const std::string& method, const ImageRgb8& rgb,
                       const depth::SparseDepth& input, const SrEvalOptions& options) {
  const auto start = internal::Clock::now();
  MethodResult result;
  if (method == "nearest") {
    result.depth = depth::InterpolateNearest(input);
  } else if (method == "linear") {
    result.depth = depth::InterpolateLinear(input);
  } else if (method == "joint_bilateral") {
    result.depth = depth::JointBilateralUpsample(rgb, input, options.filters);
  } else if (method == "guided") {
    result.depth = depth::GuidedUpsample(rgb, input, options.filters);
  } else {
    depth::SuperResolutionResult solved =
        method == "mrf" ? depth::SolveMrf(rgb, input, options.mrf)
                        : depth::SolveDiebelThrun(rgb, input, options.diebel_thrun);
    result.depth = std::move(solved.depth_m);
    result.iterations = solved.iterations;
  }
  result.ms = internal::MsSince(start);
  return result;
}

// Moves a seeded share of `all`'s points into `held_out`, the rest into `input`.
void Split(const depth::SparseDepth& all, double fraction, std::mt19937_64& rng,
           depth::SparseDepth& input, depth::SparseDepth& held_out) {
  input = held_out = depth::SparseDepth{all.width, all.height, {}, {}};
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (size_t i = 0; i < all.pixels.size(); ++i) {
    depth::SparseDepth& to = uniform(rng) < fraction ? held_out : input;
    to.pixels.push_back(all.pixels[i]);
    to.depth_m.push_back(all.depth_m[i]);
  }
}

const scenes::SceneDescription& CheckScene(const scenes::SceneDescription& scene) {
  std::vector<Problem> problems;
  const std::string file = scene.source_file.string();
  const auto missing = [&](const char* key, const char* what) {
    problems.push_back(Problem{.file = file, .key = key, .value = "missing", .expected = what});
  };
  if (!scene.sensors.camera)
    missing("sensors.camera", "expected a perspective camera to upsample for");
  if (!scene.sensors.tilting_laser)
    missing("sensors.tilting_laser", "expected the laser to upsample");
  if (!scene.trajectory)
    missing("trajectory", "expected waypoints: the views are taken along them");
  if (!problems.empty()) throw InputError(std::move(problems));
  return scene;
}

// Per-method sums over every view.
struct MethodTotals {
  ErrorSums all, edge, held_out;
  double normal_median = 0.0, normal_under_10 = 0.0, planar_median = 0.0, ms = 0.0;
  int planar_views = 0;
  int normal_views = 0;  // views with a scored true normal.
  int views = 0;
};

// The warm-started MRF's rows: the frame after each view, solved from the view's result.
constexpr char kWarmMethod[] = "mrf_warm";

std::string Number(double value, int decimals) {
  if (!std::isfinite(value)) return "nan";
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string RowsCsv(const std::vector<SrRow>& rows) {
  std::ostringstream out;
  out << "method,view,rmse_m,mae_m,edge_rmse_m,edge_mae_m,held_out_rmse_m,held_out_mae_m,"
         "normal_median_deg,normal_under_10_pct,planar_normal_median_deg,ms,iterations\n";
  for (const SrRow& r : rows) {
    out << r.method << "," << r.view << "," << Number(r.rmse_m, 5) << "," << Number(r.mae_m, 5)
        << "," << Number(r.edge_rmse_m, 5) << "," << Number(r.edge_mae_m, 5) << ","
        << Number(r.held_out_rmse_m, 5) << "," << Number(r.held_out_mae_m, 5) << ","
        << Number(r.normal_median_deg, 2) << "," << Number(r.normal_under_10_pct, 1) << ","
        << Number(r.planar_normal_median_deg, 2) << "," << Number(r.ms, 1) << "," << r.iterations
        << "\n";
  }
  return out.str();
}

std::string MethodsCsv(const std::vector<SrMethodSummary>& methods) {
  std::ostringstream out;
  out << "method,rmse_m,mae_m,edge_rmse_m,held_out_rmse_m,normal_median_deg,"
         "normal_under_10_pct,planar_normal_median_deg,mean_ms\n";
  for (const SrMethodSummary& m : methods) {
    out << m.method << "," << Number(m.rmse_m, 5) << "," << Number(m.mae_m, 5) << ","
        << Number(m.edge_rmse_m, 5) << "," << Number(m.held_out_rmse_m, 5) << ","
        << Number(m.normal_median_deg, 2) << "," << Number(m.normal_under_10_pct, 1) << ","
        << Number(m.planar_normal_median_deg, 2) << "," << Number(m.mean_ms, 1) << "\n";
  }
  return out.str();
}

}  // namespace

namespace {

// One rendered view with its registered laser depths, ready to score.
struct ViewData {
  int frame = 0;
  Pose2 pose;
  CameraImage image;
  ImageF32 truth;  // z-depth.
  depth::RegisteredDepth registered;
  depth::SparseDepth input, held_out;
};

// What a view is scored against: the true scene representation and the masks.
struct ViewTruth {
  SceneRepresentation scene;
  internal::ScoringMasks masks;
};

ViewTruth TruthOf(const ViewData& data, const SrEvalOptions& options) {
  ViewTruth truth;
  truth.scene = depth::MakeSceneRepresentation(data.image.rgb, data.truth, data.image.camera,
                                               options.normals);
  internal::MaskOptions mask_options;
  mask_options.edge_jump_m = options.edge_jump_m;
  mask_options.edge_jump_fraction = options.edge_jump_fraction;
  mask_options.edge_radius_px = options.edge_radius_px;
  mask_options.normal_radius_px = options.normals.radius_px;
  mask_options.planar_tolerance_m = options.planar_tolerance_m;
  truth.masks = internal::MakeScoringMasks(data.truth, truth.scene, data.input, mask_options);
  return truth;
}

// Scores one method's result on a view: appends its row, adds to its totals and returns its
// scene representation (for the pictures).
SceneRepresentation ScoreResult(const std::string& method, int view, const MethodResult& result,
                                const ViewData& data, const ViewTruth& truth,
                                const SrEvalOptions& options, MethodTotals& t,
                                SrEvalSummary& summary) {
  SceneRepresentation estimated = depth::MakeSceneRepresentation(
      data.image.rgb, result.depth, data.image.camera, options.normals);
  const internal::ScoringMasks& masks = truth.masks;
  const ErrorSums all = internal::DepthErrors(result.depth, data.truth, masks.scored);
  const ErrorSums edge = internal::DepthErrors(result.depth, data.truth, masks.edge);
  const ErrorSums held_out = internal::HeldOutErrors(result.depth, data.held_out);
  const internal::NormalErrors normals =
      internal::CompareNormals(estimated.normals, truth.scene.normals, masks.scored, masks.planar);
  summary.rows.push_back(SrRow{.method = method,
                               .view = view,
                               .rmse_m = all.Rmse(),
                               .mae_m = all.Mae(),
                               .edge_rmse_m = edge.Rmse(),
                               .edge_mae_m = edge.Mae(),
                               .held_out_rmse_m = held_out.Rmse(),
                               .held_out_mae_m = held_out.Mae(),
                               .normal_median_deg = normals.median_deg,
                               .normal_under_10_pct = normals.under_10_pct,
                               .planar_normal_median_deg = normals.planar_median_deg,
                               .ms = result.ms,
                               .iterations = result.iterations});
  t.all.Merge(all);
  t.edge.Merge(edge);
  t.held_out.Merge(held_out);
  if (std::isfinite(normals.median_deg)) {
    t.normal_median += normals.median_deg;
    t.normal_under_10 += normals.under_10_pct;
    ++t.normal_views;
  }
  if (std::isfinite(normals.planar_median_deg)) {
    t.planar_median += normals.planar_median_deg;
    ++t.planar_views;
  }
  t.ms += result.ms;
  ++t.views;
  return estimated;
}

// Where the MRF's solve at full resolution starts without a warm start (MrfOptions::start):
// the first-order solution, or the interpolation its coarsest level starts from.
ImageF32 MrfStart(const ViewData& data, const depth::MrfOptions& mrf) {
  switch (mrf.start) {
    case depth::MrfOptions::Start::kFirstOrder: {
      depth::MrfOptions first_order = mrf;
      first_order.start = depth::MrfOptions::Start::kLinear;
      return depth::SolveDiebelThrun(data.image.rgb, data.input, first_order).depth_m;
    }
    case depth::MrfOptions::Start::kLinear:
      return depth::InterpolateLinear(data.input);
    case depth::MrfOptions::Start::kNearest:
      break;
  }
  return depth::InterpolateNearest(data.input);
}

// Every method of SrMethods() on one view; appends their rows, adds to the totals, draws the
// pictures of the first views, and returns the MRF's depth (the next frame's warm start).
ImageF32 ScoreView(int view, const ViewData& data, const SrEvalOptions& options,
                   std::vector<MethodTotals>& totals, SrEvalSummary& summary) {
  const ViewTruth truth = TruthOf(data, options);
  summary.scored_pixels += cv::countNonZero(truth.masks.scored);
  summary.edge_pixels += cv::countNonZero(truth.masks.edge);
  summary.planar_pixels += cv::countNonZero(truth.masks.planar);
  summary.held_out_points += static_cast<long>(data.held_out.pixels.size());
  const std::vector<std::string>& methods = SrMethods();
  MethodResult mrf;
  SceneRepresentation mrf_scene;
  for (size_t m = 0; m < methods.size(); ++m) {
    MethodResult result = RunMethod(methods[m], data.image.rgb, data.input, options);
    SceneRepresentation estimated =
        ScoreResult(methods[m], view, result, data, truth, options, totals[m], summary);
    if (methods[m] == "mrf") {
      mrf = std::move(result);
      mrf_scene = std::move(estimated);
    }
  }
  if (view < options.pictures) {
    const ImageF32 initial = MrfStart(data, options.mrf);
    std::ostringstream prefix;
    prefix << "view_" << std::setw(3) << std::setfill('0') << view;
    internal::WriteSrPictures(options.out / prefix.str(), {.rgb = &data.image.rgb,
                                                           .input = &data.input,
                                                           .held_out = &data.held_out,
                                                           .truth = &data.truth,
                                                           .initial = &initial,
                                                           .mrf = &mrf.depth,
                                                           .mrf_normals = &mrf_scene.normals,
                                                           .scored = &truth.masks.scored});
  }
  return std::move(mrf.depth);
}

// Renders the camera at `pose`, sweeps the tilting laser there (standing still) and registers
// it; the points are split into input and held out. Too few points: see registered.stats.
ViewData MakeView(int frame, const Pose2& pose, const scenes::SceneDescription& scene,
                  sim::Simulator& simulator, const sim::LaserScanner& scanner,
                  const SrEvalOptions& options, std::mt19937_64& rng) {
  const CameraSensor& sensor = *scene.sensors.camera;
  ViewData data;
  data.frame = frame;
  data.pose = pose;
  data.image = simulator.RenderCamera(pose).image;
  data.truth = DepthFromRange(data.image.camera, data.image.range);
  const LaserScan scan = scanner.Scan(*scene.sensors.tilting_laser, pose, rng);
  data.registered = depth::RegisterScan(scan, depth::StandingGeometry(sensor, pose, data.truth));
  if (data.registered.stats.kept >= options.min_points) {
    Split(data.registered.depth, options.held_out_fraction, rng, data.input, data.held_out);
  }
  return data;
}

// The frame after `data`, warm_step_m further along the robot's heading: the MRF warm-started
// from `previous` (the view's result, warped by the camera's motion, depth/warm_start.h), scored
// as kWarmMethod. Skipped if that frame has too few laser points.
void ScoreWarmStart(int view, const ViewData& data, const ImageF32& previous,
                    const scenes::SceneDescription& scene, sim::Simulator& simulator,
                    const sim::LaserScanner& scanner, const SrEvalOptions& options,
                    std::mt19937_64& rng, MethodTotals& totals, SrEvalSummary& summary) {
  Pose2 pose = data.pose;
  pose.x += options.warm_step_m * std::cos(pose.yaw);
  pose.y += options.warm_step_m * std::sin(pose.yaw);
  const ViewData next = MakeView(data.frame, pose, scene, simulator, scanner, options, rng);
  if (next.registered.stats.kept < options.min_points) return;
  const auto start = internal::Clock::now();
  const Eigen::Isometry3d T_current_previous =
      next.image.T_world_camera.inverse() * data.image.T_world_camera;
  const ImageF32 warped = depth::WarpDepth(previous, next.image.camera, T_current_previous);
  depth::MrfOptions mrf = options.mrf;
  if (options.warm_max_iterations > 0) mrf.max_iterations = options.warm_max_iterations;
  depth::SuperResolutionResult solved = depth::SolveMrf(next.image.rgb, next.input, mrf, &warped);
  MethodResult result{.depth = std::move(solved.depth_m),
                      .ms = internal::MsSince(start),
                      .iterations = solved.iterations};
  ScoreResult(kWarmMethod, view, result, next, TruthOf(next, options), options, totals, summary);
}

std::vector<SrMethodSummary> Summaries(const std::vector<MethodTotals>& totals) {
  std::vector<SrMethodSummary> methods;
  for (size_t m = 0; m < totals.size(); ++m) {
    const MethodTotals& t = totals[m];
    if (t.views == 0) continue;
    methods.push_back(
        {.method = m < SrMethods().size() ? SrMethods()[m] : kWarmMethod,
         .rmse_m = t.all.Rmse(),
         .mae_m = t.all.Mae(),
         .edge_rmse_m = t.edge.Rmse(),
         .held_out_rmse_m = t.held_out.Rmse(),
         .normal_median_deg = t.normal_views == 0 ? kNaN : t.normal_median / t.normal_views,
         .normal_under_10_pct = t.normal_views == 0 ? kNaN : t.normal_under_10 / t.normal_views,
         .planar_normal_median_deg = t.planar_views == 0 ? kNaN : t.planar_median / t.planar_views,
         .mean_ms = t.ms / t.views});
  }
  return methods;
}

}  // namespace

SrEvalSummary RunSrEval(const SrEvalOptions& options) {
  ThrowIfInvalid(options.Validate());
  const SceneFile file = LoadSceneFile(options.scene, options.overrides);
  const scenes::SceneDescription& scene = CheckScene(file.scene);
  const sim::RobotPath path = sim::DriveTrajectory(scene);
  sim::SimulatorOptions sim_options;
  sim_options.compute_visible_fraction = false;
  sim::Simulator simulator(scene, sim_options);
  const sim::LaserScanner scanner(simulator.world());
  fs::create_directories(options.out);
  fs::remove(options.out / "summary.json");  // written last: present only when complete.

  SrEvalSummary summary;
  summary.scene_name = scene.name;
  std::vector<MethodTotals> totals(SrMethods().size() + 1);  // the last for kWarmMethod.
  std::ostringstream views_csv;
  views_csv << "view,frame,x,y,yaw_deg,laser_hits,registered,held_out,occluded,outside,behind\n";
  const int max_attempts = 20 * options.views;
  int attempt = 0;
  while (summary.views < options.views && attempt < max_attempts) {
    std::mt19937_64 rng(DeriveSeed(options.seed, streams::kDepthViews, attempt++));
    const int frame =
        std::uniform_int_distribution<int>(0, static_cast<int>(path.frames.size()) - 1)(rng);
    Pose2 pose = path.frames[frame].T_world_robot;
    pose.yaw = WrapAngle(std::uniform_real_distribution<double>(-kPi, kPi)(rng));
    const ViewData data = MakeView(frame, pose, scene, simulator, scanner, options, rng);
    if (data.registered.stats.kept < options.min_points) continue;
    const int view = summary.views++;
    const depth::RegistrationStats& s = data.registered.stats;
    views_csv << view << "," << data.frame << "," << Number(data.pose.x, 3) << ","
              << Number(data.pose.y, 3) << "," << Number(RadToDeg(data.pose.yaw), 2) << ","
              << s.hits << "," << s.kept << "," << data.held_out.pixels.size() << "," << s.occluded
              << "," << s.outside << "," << s.behind << "\n";
    const ImageF32 mrf = ScoreView(view, data, options, totals, summary);
    if (options.warm_step_m > 0.0) {
      ScoreWarmStart(view, data, mrf, scene, simulator, scanner, options, rng, totals.back(),
                     summary);
    }
    if (options.progress) options.progress(summary.views, options.views);
  }
  if (summary.views < options.views) {
    throw InputError(
        Problem{.file = scene.source_file.string(),
                .key = "--views",
                .value = std::to_string(options.views),
                .expected = "expected views where at least " + std::to_string(options.min_points) +
                            " laser points register into the camera image; found " +
                            std::to_string(summary.views) + " in " + std::to_string(max_attempts) +
                            " tries (is the camera looking where the tilting laser scans?)"});
  }
  summary.methods = Summaries(totals);
  std::ofstream(options.out / "sr_eval.csv") << RowsCsv(summary.rows);
  std::ofstream(options.out / "sr_eval_summary.csv") << MethodsCsv(summary.methods);
  std::ofstream(options.out / "views.csv") << views_csv.str();
  std::ofstream(options.out / "summary.json") << SrEvalJson(summary);
  return summary;
}

std::string SrEvalJson(const SrEvalSummary& summary) {
  const auto number = [](double value) -> nlohmann::ordered_json {
    if (!std::isfinite(value)) return nullptr;
    return std::round(value * 1e6) / 1e6;
  };
  nlohmann::ordered_json methods = nlohmann::ordered_json::array();
  for (const SrMethodSummary& m : summary.methods) {
    methods.push_back({{"method", m.method},
                       {"rmse_m", number(m.rmse_m)},
                       {"mae_m", number(m.mae_m)},
                       {"edge_rmse_m", number(m.edge_rmse_m)},
                       {"held_out_rmse_m", number(m.held_out_rmse_m)},
                       {"normal_median_deg", number(m.normal_median_deg)},
                       {"normal_under_10_pct", number(m.normal_under_10_pct)},
                       {"planar_normal_median_deg", number(m.planar_normal_median_deg)},
                       {"mean_ms", number(m.mean_ms)}});
  }
  nlohmann::ordered_json j;
  j["scene"] = summary.scene_name;
  j["views"] = summary.views;
  j["scored_pixels"] = summary.scored_pixels;
  j["edge_pixels"] = summary.edge_pixels;
  j["planar_pixels"] = summary.planar_pixels;
  j["held_out_points"] = summary.held_out_points;
  j["methods"] = std::move(methods);
  return j.dump(1) + "\n";
}

}  // namespace semloc::harness

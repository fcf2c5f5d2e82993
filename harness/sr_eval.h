#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "depth/baselines.h"
#include "depth/normals.h"
#include "depth/super_resolution.h"

namespace semloc::harness {

// Options of RunSrEval (`semloc sr-eval`): seed 002's depth super-resolution against the
// classic upsamplers on rendered views, scored against the renderer's dense range.
struct SrEvalOptions {
  std::filesystem::path scene;  // needs sensors.camera, sensors.tilting_laser and a trajectory.
  std::vector<std::string> overrides;  // "dotted.key=VALUE".
  int views = 20;                      // >= 1.
  // Picks the viewpoints: trajectory frames with a random heading (core/random.h stream
  // kDepthViews), and the held-out laser points and laser noise of each.
  std::uint64_t seed = 1;
  // Share of each view's registered laser points kept from every method and scored instead
  // (the paper's protocol), in [0, 0.9].
  double held_out_fraction = 0.1;
  // A view is used only if at least this many laser points register into its image; > 0.
  int min_points = 2000;
  // Depth edges: neighbouring true depths differing by more than edge_jump_m plus
  // edge_jump_fraction of the nearer; the edge region is within edge_radius_px of one.
  double edge_jump_m = 0.05;
  double edge_jump_fraction = 0.02;
  int edge_radius_px = 2;
  // A pixel is on a planar surface when every true point of its normal neighbourhood lies within
  // planar_tolerance_m of the plane through it with its true normal; > 0.
  double planar_tolerance_m = 0.002;
  // After each view the robot moves this far ahead (metres; a 10 Hz camera at 0.5 m/s) and the
  // MRF solves that frame warm-started from the view's result (rows "mrf_warm"); 0: skip; >= 0.
  double warm_step_m = 0.05;
  // L-BFGS iteration cap of the warm-started solve (its early stop); 0: mrf.max_iterations.
  int warm_max_iterations = 0;
  depth::MrfOptions mrf;
  // Diebel-Thrun's own options, tuned like the MRF's on the held-out views (docs/depth.md): a
  // stronger data term, a tighter tolerance (without it it stops visibly short), and the start
  // it does best from.
  depth::MrfOptions diebel_thrun = [] {
    depth::MrfOptions o;
    o.k = 10.0;
    o.tolerance = 1e-4;
    o.start = depth::MrfOptions::Start::kNearest;
    return o;
  }();
  depth::FilterOptions filters;
  depth::NormalOptions normals;
  int pictures = 3;           // views drawn as pictures (the first ones), >= 0.
  std::filesystem::path out;  // sr_eval.csv, sr_eval_summary.csv, views.csv, summary.json.
  std::function<void(int, int)> progress;  // (views done, views), after each view.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// The method names of sr_eval.csv, in its order; with warm_step_m > 0 every view adds a row
// "mrf_warm" after them.
const std::vector<std::string>& SrMethods();

// One method on one view (a row of sr_eval.csv). Errors are NaN where a region is empty.
struct SrRow {
  std::string method;
  int view = 0;
  double rmse_m = 0.0, mae_m = 0.0;                    // every scored pixel.
  double edge_rmse_m = 0.0, edge_mae_m = 0.0;          // scored pixels near depth edges.
  double held_out_rmse_m = 0.0, held_out_mae_m = 0.0;  // at the held-out laser points.
  double normal_median_deg = 0.0;  // angle to the true normal, every scored pixel.
  double normal_under_10_pct = 0.0;
  double planar_normal_median_deg = 0.0;  // on planar surfaces only.
  double ms = 0.0;                        // wall clock of the method.
  int iterations = 0;                     // L-BFGS iterations (MRFs), else 0.
};

// One method over every view: errors pooled over all views' pixels (RMSE of the union), the
// normal medians and ms averaged over views.
struct SrMethodSummary {
  std::string method;
  double rmse_m = 0.0, mae_m = 0.0;
  double edge_rmse_m = 0.0, held_out_rmse_m = 0.0;
  double normal_median_deg = 0.0, normal_under_10_pct = 0.0, planar_normal_median_deg = 0.0;
  double mean_ms = 0.0;
};

struct SrEvalSummary {
  std::string scene_name;
  int views = 0;
  long scored_pixels = 0, edge_pixels = 0, planar_pixels = 0, held_out_points = 0;
  std::vector<SrRow> rows;               // method-major within each view.
  std::vector<SrMethodSummary> methods;  // in SrMethods() order.
};

// Renders the views, registers the tilting laser into each, upsamples with every method and
// scores them; writes the files and pictures to `out`. Pixels are scored where the true depth
// is finite and inside the convex hull of the laser points (outside, every method extrapolates).
// Throws InputError for bad options or a scene without camera, tilting laser or trajectory.
SrEvalSummary RunSrEval(const SrEvalOptions& options);

// summary.json's text.
std::string SrEvalJson(const SrEvalSummary& summary);

}  // namespace semloc::harness

#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/bearing_heatmap.h"
#include "core/labelled_bearing.h"
#include "core/object_map.h"
#include "core/pose2.h"
#include "localization/floor_plan.h"

namespace semloc::localization {

// The per-measurement cost of a bearing residual r (radians, wrapped).
enum class BearingLoss {
  // r^2: seed 001 eq. 1-2 with the squared residual (the printed plain sum cannot be minimised;
  // docs/localization.md). An unassociated measurement costs pi^2, the largest r^2.
  kSquared,
  // min(r^2, truncation^2): robust to hallucinations and confused classes; an unassociated
  // measurement costs truncation^2.
  kTruncated,
};

// Options for GridLocalizer. Seed 001 section 5 gives the grid; the rest is not in the paper.
struct GridLocalizerOptions {
  double cell_m = 0.1;                  // seed 001: 10 cm x 10 cm; > 0.
  double heading_step = DegToRad(1.0);  // seed 001: pi / 180; > 0, at most pi / 2.
  BearingLoss loss = BearingLoss::kTruncated;
  double truncation = DegToRad(5.0);  // kTruncated's cut-off, radians, in (0, pi].
  // Instances farther than this from a cell cannot be associated there (metres, > 0);
  // infinite by default, as in seed 001's lab where every object is in view.
  double max_range_m = std::numeric_limits<double>::infinity();
  // A bearing with a range estimate r can only be associated with instances between
  // r / (1 + range_tolerance) and r * (1 + range_tolerance) away (> 0; infinity ignores ranges).
  // Not in seed 001, which has bearings only; docs/recognition.md.
  double range_tolerance = 0.5;
  // Bearings with lower confidence are ignored; [0, 1].
  double min_confidence = 0.0;
  // The best `num_candidates` (>= 1) local minima of the grid cost are re-scored with the
  // exact one-to-one association and, with `refine`, moved off the grid by Gauss-Newton on
  // (x, y, yaw) (at most one cell diagonal away from their cell).
  int num_candidates = 20;
  bool refine = true;
  int num_runner_ups = 5;               // >= 0: other modes returned beside the best.
  double runner_up_separation_m = 1.0;  // >= 0: minimum distance between returned modes.

  // Every violated constraint, one per line, or "" if valid, e.g.
  // "GridLocalizerOptions.cell_m = 0: must be > 0 (metres)".
  std::string Validate() const;
};

// A pose with its cost.
struct GridPose {
  Pose2 pose;
  double cost = 0.0;    // sum of per-measurement losses, radians^2.
  int num_inliers = 0;  // measurements associated with an instance (within truncation).
  // Instance id associated with each used measurement (in the order of `used`), 0 for none.
  std::vector<int> association;
};

struct GridLocalizerResult {
  GridPose best;
  std::vector<GridPose> runner_ups;  // lowest cost first, each runner_up_separation_m apart.
  int num_measurements = 0;          // bearings used (after min_confidence); 0: pose is a guess.
  LabelledBearings used;
  // Min over headings of the grid cost (without the one-to-one constraint) per cell, row-major
  // from `origin` (the corner of cell 0), `cols` x `rows` cells of `cell_m`; +inf where the
  // floor plan is occupied.
  std::vector<float> cost_map;
  int cols = 0, rows = 0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double cell_m = 0.0;
  double ms = 0.0;  // wall time of Locate.
};

// Global localization from the labelled bearings of one panorama (seed 001 eq. 1-3, with
// bearing = atan2(y_M - y_R, x_M - x_R) - theta_R under docs/design.md's conventions): every cell
// centre of a cell_m grid over the floor times every heading_step heading; each measurement
// is associated with an instance of its class such that no instance takes two measurements;
// cost = sum of losses of the wrapped residuals. Stateless after construction; Locate is const
// and may run on several threads.
class GridLocalizer {
 public:
  // Grid over [floor_min, floor_max] (world metres); cells whose centre the floor plan marks
  // occupied are skipped. Throws semloc::InputError listing every violation of
  // options.Validate(), map.Validate(), "ObjectMap: no landmarks: the grid localizer needs at
  // least one", or an empty floor.
  GridLocalizer(const GridLocalizerOptions& options, const ObjectMap& map,
                const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                std::optional<FloorPlan> floor_plan = std::nullopt);

  // Throws semloc::InputError naming the bearing if its class is not in the map or its bearing
  // is not finite. With no usable bearing, returns the floor centre with num_measurements 0.
  GridLocalizerResult Locate(const LabelledBearings& bearings) const;
  // Soft detections: the peaks of each heatmap (PeaksOfHeatmap with `peak_threshold`,
  // `min_separation` radians) become the labelled bearings.
  GridLocalizerResult Locate(const std::vector<BearingHeatmap>& heatmaps, double peak_threshold,
                             double min_separation) const;

  // The exact cost of `T_world_robot` with the best one-to-one association (bearings used as
  // given, no confidence filter).
  GridPose Evaluate(const Pose2& T_world_robot, const LabelledBearings& bearings) const;

 private:
  // The landmarks of the measured classes (positions) and, per measurement, the indices of its
  // class's among them.
  struct RelevantLandmarks {
    std::vector<double> x, y;
    std::vector<std::vector<int>> candidates;
  };
  RelevantLandmarks Relevant(const LabelledBearings& used) const;
  // Fills result.cost_map (min over headings of the grid cost per free cell); returns the first
  // heading of that minimum per cell.
  std::vector<int> SweepCostMap(const LabelledBearings& used, GridLocalizerResult& result) const;
  // Re-scores the cost map's lowest local minima exactly into result.best and runner_ups.
  void SelectModes(const LabelledBearings& used, const std::vector<int>& best_heading,
                   GridLocalizerResult& result) const;
  GridPose Refine(const GridPose& start, const LabelledBearings& bearings) const;
  double Loss(double residual) const;
  double MissCost() const;

  GridLocalizerOptions options_;
  ObjectMap map_;
  Eigen::Vector2d floor_min_, floor_max_;
  std::optional<FloorPlan> floor_plan_;
  int cols_ = 0, rows_ = 0, headings_ = 0;
  std::vector<std::vector<int>> landmarks_of_class_;  // indices into map_.landmarks.
};

}  // namespace semloc::localization

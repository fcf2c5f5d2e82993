#include "localization/grid_localizer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/bearings.h"
#include "core/error.h"
#include "localization/internal/assignment.h"
#include "localization/internal/fast_math.h"
#include "localization/internal/format.h"
#include "localization/internal/landmarks_by_class.h"

namespace semloc::localization {
namespace {

using internal::AssignRows;
using internal::FastAtan2;
using internal::Num;

// Squared distances at which an instance may take `bearing`: max_range, narrowed by the
// bearing's range estimate if it has one.
struct RangeWindow {
  double min2 = 0.0, max2 = 0.0;
  bool Admits(double distance2) const { return distance2 >= min2 && distance2 <= max2; }
};

RangeWindow WindowOf(const LabelledBearing& bearing, const GridLocalizerOptions& options) {
  RangeWindow w{0.0, options.max_range_m * options.max_range_m};
  if (std::isfinite(bearing.range_m) && std::isfinite(options.range_tolerance)) {
    const double far = bearing.range_m * (1.0 + options.range_tolerance);
    const double near = bearing.range_m / (1.0 + options.range_tolerance);
    w.min2 = near * near;
    w.max2 = std::min(w.max2, far * far);
  }
  return w;
}

}  // namespace

std::string GridLocalizerOptions::Validate() const {
  std::ostringstream out;
  const std::string p = "GridLocalizerOptions.";
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
    out << p << "cell_m = " << Num(cell_m) << ": must be > 0 (metres)\n";
  }
  if (!(heading_step > 0.0 && heading_step <= 0.5 * kPi)) {
    out << p << "heading_step = " << Num(heading_step) << ": must be in (0, pi/2] (radians)\n";
  }
  if (!(truncation > 0.0 && truncation <= kPi)) {
    out << p << "truncation = " << Num(truncation) << ": must be in (0, pi] (radians)\n";
  }
  if (!(max_range_m > 0.0)) {
    out << p << "max_range_m = " << Num(max_range_m) << ": must be > 0 (metres)\n";
  }
  if (!(range_tolerance > 0.0)) {
    out << p << "range_tolerance = " << Num(range_tolerance)
        << ": must be > 0 (infinity: ignore)\n";
  }
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0)) {
    out << p << "min_confidence = " << Num(min_confidence) << ": must be in [0, 1]\n";
  }
  if (num_candidates < 1) out << p << "num_candidates = " << num_candidates << ": must be >= 1\n";
  if (num_runner_ups < 0) out << p << "num_runner_ups = " << num_runner_ups << ": must be >= 0\n";
  if (!(runner_up_separation_m >= 0.0)) {
    out << p << "runner_up_separation_m = " << Num(runner_up_separation_m)
        << ": must be >= 0 (metres)\n";
  }
  return out.str();
}

GridLocalizer::GridLocalizer(const GridLocalizerOptions& options, const ObjectMap& map,
                             const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                             std::optional<FloorPlan> floor_plan)
    : options_(options),
      map_(map),
      floor_min_(floor_min),
      floor_max_(floor_max),
      floor_plan_(std::move(floor_plan)) {
  std::string violations = options.Validate() + map.Validate();
  if (map.landmarks.empty()) {
    violations += "ObjectMap: no landmarks: the grid localizer needs at least one\n";
  }
  if (!floor_min.allFinite() || !floor_max.allFinite() || !(floor_min.x() < floor_max.x()) ||
      !(floor_min.y() < floor_max.y())) {
    violations += "GridLocalizer floor: expected finite corners with floor_min below floor_max\n";
  }
  ThrowIfInvalid(violations);
  cols_ = std::max(
      1, static_cast<int>(std::ceil((floor_max.x() - floor_min.x()) / options.cell_m - 1e-9)));
  rows_ = std::max(
      1, static_cast<int>(std::ceil((floor_max.y() - floor_min.y()) / options.cell_m - 1e-9)));
  headings_ = static_cast<int>(std::lround(kTwoPi / options.heading_step));
  landmarks_of_class_ = internal::LandmarksByClass(map_);
}

double GridLocalizer::Loss(double residual) const {
  const double r2 = residual * residual;
  return options_.loss == BearingLoss::kTruncated
             ? std::min(r2, options_.truncation * options_.truncation)
             : r2;
}

double GridLocalizer::MissCost() const {
  return options_.loss == BearingLoss::kTruncated ? options_.truncation * options_.truncation
                                                  : kPi * kPi;
}

GridPose GridLocalizer::Evaluate(const Pose2& T_world_robot,
                                 const LabelledBearings& bearings) const {
  GridPose result;
  result.pose = T_world_robot;
  result.association.assign(bearings.size(), 0);
  const double miss = MissCost();
  for (std::size_t c = 0; c < landmarks_of_class_.size(); ++c) {
    std::vector<int> rows;
    for (std::size_t k = 0; k < bearings.size(); ++k) {
      if (bearings[k].class_id == static_cast<int>(c) + 1) rows.push_back(static_cast<int>(k));
    }
    if (rows.empty()) continue;
    std::vector<int> columns;
    std::vector<double> distance2;
    for (int l : landmarks_of_class_[c]) {
      const Eigen::Vector2d d =
          map_.landmarks[l].xyz_world.head<2>() - Eigen::Vector2d(T_world_robot.x, T_world_robot.y);
      columns.push_back(l);
      distance2.push_back(d.squaredNorm());
    }
    // Columns: the instances, then one "unassociated" column per measurement.
    const std::size_t width = columns.size() + rows.size();
    std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(width, miss));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const RangeWindow window = WindowOf(bearings[rows[i]], options_);
      for (std::size_t j = 0; j < columns.size(); ++j) {
        if (!window.Admits(distance2[j])) continue;
        const double predicted =
            T_world_robot.BearingTo(map_.landmarks[columns[j]].xyz_world.head<2>());
        cost[i][j] = Loss(AngleDifference(bearings[rows[i]].bearing, predicted));
      }
    }
    const std::vector<int> assigned = AssignRows(cost);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const int j = assigned[i];
      result.cost += cost[i][j];
      if (j < static_cast<int>(columns.size()) && cost[i][j] < miss) {
        result.association[rows[i]] = map_.landmarks[columns[j]].instance_id;
        ++result.num_inliers;
      }
    }
  }
  for (std::size_t k = 0; k < bearings.size(); ++k) {
    if (bearings[k].class_id < 1 ||
        bearings[k].class_id > static_cast<int>(map_.class_names.size())) {
      result.cost += miss;
    }
  }
  return result;
}

GridPose GridLocalizer::Refine(const GridPose& start, const LabelledBearings& bearings) const {
  GridPose best = start;
  const double max_shift = std::sqrt(2.0) * options_.cell_m;
  Pose2 pose = start.pose;
  std::vector<int> association = start.association;
  for (int round = 0; round < 2; ++round) {
    for (int iteration = 0; iteration < 6; ++iteration) {
      std::vector<Eigen::Vector3d> rows;
      std::vector<double> residuals;
      for (std::size_t k = 0; k < bearings.size(); ++k) {
        if (association[k] == 0) continue;
        const Landmark* l = map_.FindInstance(association[k]);
        const double dx = l->xyz_world.x() - pose.x, dy = l->xyz_world.y() - pose.y;
        const double d2 = std::max(dx * dx + dy * dy, 1e-6);
        residuals.push_back(AngleDifference(bearings[k].bearing,
                                            pose.BearingTo({l->xyz_world.x(), l->xyz_world.y()})));
        rows.emplace_back(-dy / d2, dx / d2, 1.0);
      }
      if (residuals.empty()) break;
      Eigen::Vector3d step = Eigen::Vector3d::Zero();
      if (residuals.size() >= 3) {
        Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
        Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < rows.size(); ++i) {
          jtj += rows[i] * rows[i].transpose();
          jtr += rows[i] * residuals[i];
        }
        jtj.diagonal() += Eigen::Vector3d::Constant(1e-9);
        step = -jtj.ldlt().solve(jtr);
      } else {
        double mean = 0.0;
        for (double r : residuals) mean += r;
        step.z() = -mean / residuals.size();
      }
      if (!step.allFinite()) break;
      pose = Pose2{pose.x + step.x(), pose.y + step.y(), WrapAngle(pose.yaw + step.z())};
      if (step.norm() < 1e-9) break;
    }
    if (std::hypot(pose.x - start.pose.x, pose.y - start.pose.y) > max_shift) break;
    if (floor_plan_ && !floor_plan_->IsFree({pose.x, pose.y})) break;
    const GridPose candidate = Evaluate(pose, bearings);
    if (candidate.cost > best.cost) break;
    best = candidate;
    association = candidate.association;
  }
  return best;
}

GridLocalizerResult GridLocalizer::Locate(const std::vector<BearingHeatmap>& heatmaps,
                                          double peak_threshold, double min_separation) const {
  LabelledBearings bearings;
  for (const BearingHeatmap& heatmap : heatmaps) {
    const LabelledBearings peaks = PeaksOfHeatmap(heatmap, peak_threshold, min_separation);
    bearings.insert(bearings.end(), peaks.begin(), peaks.end());
  }
  return Locate(bearings);
}

namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void CheckBearings(const LabelledBearings& bearings, int num_classes) {
  std::vector<Problem> problems;
  for (std::size_t k = 0; k < bearings.size(); ++k) {
    const LabelledBearing& b = bearings[k];
    if (b.class_id < 1 || b.class_id > num_classes || !std::isfinite(b.bearing)) {
      problems.push_back({"", 0, "bearings[" + std::to_string(k) + "]",
                          "class " + std::to_string(b.class_id) + ", bearing " + Num(b.bearing),
                          "a class of the map in [1, " + std::to_string(num_classes) +
                              "] and a finite bearing (radians)"});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

// One cell's grid cost per heading: total[h] = base + the sum over measurements of their best
// (negative) offset below the miss cost at heading h; scratch holds one measurement's, over the
// windows of its candidates (`windows`: first headings), min over candidates, 0 where none
// reaches.
struct HeadingSweep {
  int num_headings = 0;  // H: grid heading h is -pi + h * step.
  double step = 0.0, inv_step = 0.0;
  double cap2 = 0.0;  // the miss cost.
  double base = 0.0;  // every measurement missed.
  int window = 0, window_length = 0;
  std::vector<double> total, scratch;
  std::vector<int> windows;
};

// Fills sweep.total for a cell from which landmark i of `relevant` has world bearing
// world_bearing[i] at squared distance distance2[i]; candidates[k] lists measurement k's,
// associable within windows[k].
void SweepHeadings(const LabelledBearings& used, const std::vector<std::vector<int>>& candidates,
                   const std::vector<RangeWindow>& ranges, const std::vector<double>& world_bearing,
                   const std::vector<double>& distance2, HeadingSweep& sweep) {
  const int H = sweep.num_headings;
  const int window = sweep.window, window_length = sweep.window_length;
  const double step = sweep.step, cap2 = sweep.cap2;
  std::vector<double>&total = sweep.total, &scratch = sweep.scratch;
  std::vector<int>& windows = sweep.windows;
  std::fill(total.begin(), total.end(), sweep.base);
  for (std::size_t k = 0; k < used.size(); ++k) {
    // Heading theta makes instance l appear at beta_l - theta; the residual of measurement
    // k is phi_k - (beta_l - theta) = theta - (beta_l - phi_k).
    windows.clear();
    for (int i : candidates[k]) {
      if (!ranges[k].Admits(distance2[i])) continue;
      const double theta = internal::WrapNear(world_bearing[i] - used[k].bearing);
      // Grid heading h is -pi + h * step.
      const double u = (theta + kPi) * sweep.inv_step;
      const int centre = static_cast<int>(u + 0.5);
      int h0 = centre - window;
      if (h0 < 0) h0 += H;
      const double r0 = (centre - window - u) * step;
      // Branch-free over the window (vectorises), in at most two runs at the wrap.
      auto apply = [&](double* out, int o_begin, int o_end) {
        for (int o = o_begin; o < o_end; ++o) {
          const double residual = r0 + o * step;
          double value = residual * residual - cap2;
          value = value < 0.0 ? value : 0.0;
          double& slot = out[o - o_begin];
          slot = value < slot ? value : slot;
        }
      };
      const int first_run = std::min(window_length, H - h0);
      apply(&scratch[h0], 0, first_run);
      if (first_run < window_length) apply(&scratch[0], first_run, window_length);
      windows.push_back(h0);
    }
    // Adding the zeros outside the reach changes nothing, and zeroing after the first
    // window makes an overlapping window add nothing twice.
    for (int h0 : windows) {
      const int first_run = std::min(window_length, H - h0);
      for (int o = 0; o < first_run; ++o) {
        total[h0 + o] += scratch[h0 + o];
        scratch[h0 + o] = 0.0;
      }
      for (int o = 0; o < window_length - first_run; ++o) {
        total[o] += scratch[o];
        scratch[o] = 0.0;
      }
    }
  }
}

// The first heading of least total, and that total.
int FirstMinimum(const std::vector<double>& total, double& best_total) {
  const int H = static_cast<int>(total.size());
  // Four partial minima: one chain of dependent mins would take H latencies.
  double partial[4] = {total[0], total[0], total[0], total[0]};
  int h = 0;
  for (; h + 4 <= H; h += 4) {
    for (int j = 0; j < 4; ++j) partial[j] = total[h + j] < partial[j] ? total[h + j] : partial[j];
  }
  for (; h < H; ++h) partial[0] = total[h] < partial[0] ? total[h] : partial[0];
  best_total = std::min(std::min(partial[0], partial[1]), std::min(partial[2], partial[3]));
  int best = 0;
  while (total[best] != best_total) ++best;
  return best;
}

// Local minima of a cols x rows cost map (finite cells only; ties go to the lower index),
// lowest first.
std::vector<int> LocalMinima(const std::vector<float>& cost_map, int cols, int rows) {
  std::vector<int> minima;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int index = r * cols + c;
      const float value = cost_map[index];
      if (!std::isfinite(value)) continue;
      bool is_min = true;
      for (int dr = -1; dr <= 1 && is_min; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if ((dr == 0 && dc == 0) || rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
          const int other = rr * cols + cc;
          const float v = cost_map[other];
          if (v < value || (v == value && other < index)) {
            is_min = false;
            break;
          }
        }
      }
      if (is_min) minima.push_back(index);
    }
  }
  std::sort(minima.begin(), minima.end(), [&](int a, int b) {
    return cost_map[a] < cost_map[b] || (cost_map[a] == cost_map[b] && a < b);
  });
  return minima;
}

}  // namespace

GridLocalizer::RelevantLandmarks GridLocalizer::Relevant(const LabelledBearings& used) const {
  RelevantLandmarks relevant;
  relevant.candidates.resize(used.size());
  for (std::size_t c = 0; c < landmarks_of_class_.size(); ++c) {
    bool measured = false;
    for (const LabelledBearing& b : used)
      measured = measured || b.class_id == static_cast<int>(c) + 1;
    if (!measured) continue;
    for (int l : landmarks_of_class_[c]) {
      for (std::size_t k = 0; k < used.size(); ++k) {
        if (used[k].class_id == static_cast<int>(c) + 1)
          relevant.candidates[k].push_back(static_cast<int>(relevant.x.size()));
      }
      relevant.x.push_back(map_.landmarks[l].xyz_world.x());
      relevant.y.push_back(map_.landmarks[l].xyz_world.y());
    }
  }
  return relevant;
}

std::vector<int> GridLocalizer::SweepCostMap(const LabelledBearings& used,
                                             GridLocalizerResult& result) const {
  const RelevantLandmarks relevant = Relevant(used);
  HeadingSweep sweep;
  sweep.num_headings = headings_;
  sweep.step = kTwoPi / headings_;
  sweep.inv_step = 1.0 / sweep.step;
  const bool truncated = options_.loss == BearingLoss::kTruncated;
  const double cap = truncated ? options_.truncation : kPi;
  sweep.cap2 = MissCost();
  sweep.window = truncated ? static_cast<int>(std::ceil(cap / sweep.step)) : sweep.num_headings / 2;
  sweep.window_length = 2 * sweep.window + 1;
  sweep.total.resize(headings_);
  sweep.scratch.assign(headings_, 0.0);
  sweep.base = sweep.cap2 * static_cast<double>(used.size());
  std::vector<RangeWindow> ranges;
  for (const LabelledBearing& b : used) ranges.push_back(WindowOf(b, options_));
  const std::size_t num_relevant = relevant.x.size();
  std::vector<double> world_bearing(num_relevant);
  std::vector<double> distance2(num_relevant);
  std::vector<int> best_heading(static_cast<std::size_t>(cols_) * rows_, 0);
  result.cost_map.assign(static_cast<std::size_t>(cols_) * rows_,
                         std::numeric_limits<float>::infinity());
  for (int r = 0; r < rows_; ++r) {
    const double y = floor_min_.y() + (r + 0.5) * options_.cell_m;
    for (int c = 0; c < cols_; ++c) {
      const double x = floor_min_.x() + (c + 0.5) * options_.cell_m;
      if (floor_plan_ && !floor_plan_->IsFree({x, y})) continue;
      for (std::size_t i = 0; i < num_relevant; ++i) {
        const double dx = relevant.x[i] - x, dy = relevant.y[i] - y;
        distance2[i] = dx * dx + dy * dy;
        world_bearing[i] = FastAtan2(dy, dx);
      }
      SweepHeadings(used, relevant.candidates, ranges, world_bearing, distance2, sweep);
      double best_total = 0.0;
      const int best = FirstMinimum(sweep.total, best_total);
      const std::size_t index = static_cast<std::size_t>(r) * cols_ + c;
      result.cost_map[index] = static_cast<float>(best_total);
      best_heading[index] = best;
    }
  }
  return best_heading;
}

void GridLocalizer::SelectModes(const LabelledBearings& used, const std::vector<int>& best_heading,
                                GridLocalizerResult& result) const {
  // Local minima of the cost map, lowest first, re-scored exactly.
  const std::vector<int> minima = LocalMinima(result.cost_map, cols_, rows_);
  const double step = kTwoPi / headings_;
  const std::size_t keep =
      std::min<std::size_t>(minima.size(), options_.num_candidates + options_.num_runner_ups);
  std::vector<GridPose> scored;
  for (std::size_t i = 0; i < keep; ++i) {
    const int index = minima[i];
    const Pose2 pose{floor_min_.x() + (index % cols_ + 0.5) * options_.cell_m,
                     floor_min_.y() + (index / cols_ + 0.5) * options_.cell_m,
                     WrapAngle(-kPi + best_heading[index] * step)};
    GridPose candidate = Evaluate(pose, used);
    if (options_.refine) candidate = Refine(candidate, used);
    scored.push_back(std::move(candidate));
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const GridPose& a, const GridPose& b) { return a.cost < b.cost; });
  if (!scored.empty()) result.best = scored.front();
  for (std::size_t i = 1;
       i < scored.size() && static_cast<int>(result.runner_ups.size()) < options_.num_runner_ups;
       ++i) {
    bool far = true;
    auto distance = [&](const GridPose& a) {
      return std::hypot(a.pose.x - scored[i].pose.x, a.pose.y - scored[i].pose.y);
    };
    far = distance(result.best) >= options_.runner_up_separation_m;
    for (const GridPose& other : result.runner_ups) {
      far = far && distance(other) >= options_.runner_up_separation_m;
    }
    if (far) result.runner_ups.push_back(scored[i]);
  }
}

GridLocalizerResult GridLocalizer::Locate(const LabelledBearings& bearings) const {
  const auto start_time = std::chrono::steady_clock::now();
  CheckBearings(bearings, static_cast<int>(map_.class_names.size()));
  GridLocalizerResult result;
  for (const LabelledBearing& b : bearings) {
    if (b.confidence >= options_.min_confidence) result.used.push_back(b);
  }
  result.num_measurements = static_cast<int>(result.used.size());
  result.cols = cols_;
  result.rows = rows_;
  result.origin = floor_min_;
  result.cell_m = options_.cell_m;
  const LabelledBearings& used = result.used;
  if (used.empty()) {
    result.best.pose = Pose2{0.5 * (floor_min_.x() + floor_max_.x()),
                             0.5 * (floor_min_.y() + floor_max_.y()), 0.0};
    result.cost_map.assign(static_cast<std::size_t>(cols_) * rows_, 0.0f);
    result.ms = MsSince(start_time);
    return result;
  }
  const std::vector<int> best_heading = SweepCostMap(used, result);
  SelectModes(used, best_heading, result);
  result.ms = MsSince(start_time);
  return result;
}

}  // namespace semloc::localization

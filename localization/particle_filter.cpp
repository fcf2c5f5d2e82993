#include "localization/particle_filter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_set>

#include "core/error.h"
#include "core/bearings.h"
#include "localization/internal/fast_math.h"

namespace semloc::localization {
namespace {

using internal::FastAtan2;
using internal::WrapNear;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// floor() for values well within int range, without the library call's generality.
inline int FloorToInt(double value) {
  const int i = static_cast<int>(value);
  return i - (value < i ? 1 : 0);
}

std::string Num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

// Sub-samples per bin of the correlation tables; linear interpolation between them is exact to
// ~1e-5 of the peak for sigma >= 1 bin.
constexpr int kSubsamples = 16;
// Bumps are evaluated within this many sigmas (beyond, exp(-8) ~ 3e-4 of the peak and 6e-5 of
// the bump's mass); bumps closer than twice that are rendered together (max, eq. 7).
constexpr double kBumpSigmas = 4.0;

}  // namespace

std::string ParticleFilterOptions::Validate() const {
  std::ostringstream out;
  const std::string p = "ParticleFilterOptions.";
  auto positive = [&](const char* name, double value, const char* unit) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      out << p << name << " = " << Num(value) << ": must be > 0" << unit << "\n";
    }
  };
  auto non_negative = [&](const char* name, double value, const char* unit) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      out << p << name << " = " << Num(value) << ": must be >= 0" << unit << "\n";
    }
  };
  if (num_particles <= 0) out << p << "num_particles = " << num_particles << ": must be > 0\n";
  positive("sigma", sigma, " (radians)");
  positive("visibility_range_m", visibility_range_m, " (metres)");
  positive("visibility_cell_m", visibility_cell_m, " (metres)");
  non_negative("occlusion_end_clearance_m", occlusion_end_clearance_m, " (metres)");
  positive("camera_height_m", camera_height_m, " (metres)");
  if (!std::isfinite(landmark_sight_height_m)) {
    out << p << "landmark_sight_height_m = " << Num(landmark_sight_height_m)
        << ": must be finite (metres)\n";
  }
  non_negative("occupied_log_penalty", occupied_log_penalty, "");
  positive("likelihood_gain", likelihood_gain, "");
  non_negative("tempering_exponent", tempering_exponent, "");
  positive("inner_product_floor", inner_product_floor, "");
  non_negative("sigma_v", sigma_v, " (m/s)");
  non_negative("sigma_w", sigma_w, " (rad/s)");
  if (!(resample_ess_fraction > 0.0 && resample_ess_fraction <= 1.0)) {
    out << p << "resample_ess_fraction = " << Num(resample_ess_fraction) << ": must be in (0, 1]\n";
  }
  if (!(injection_fraction >= 0.0 && injection_fraction < 1.0)) {
    out << p << "injection_fraction = " << Num(injection_fraction) << ": must be in [0, 1)\n";
  }
  for (const auto& [name, value] : {std::pair{"injection_alpha_slow", injection_alpha_slow},
                                    {"injection_alpha_fast", injection_alpha_fast}}) {
    if (!(value >= 0.0 && value <= 1.0)) {
      out << p << name << " = " << Num(value) << ": must be in [0, 1]\n";
    }
  }
  if (injection_alpha_slow > 0.0 && !(injection_alpha_fast > injection_alpha_slow)) {
    out << p << "injection_alpha_fast = " << Num(injection_alpha_fast)
        << ": must be > injection_alpha_slow (" << Num(injection_alpha_slow) << ")\n";
  }
  if (!(sensor_reset_share >= 0.0 && sensor_reset_share <= 1.0)) {
    out << p << "sensor_reset_share = " << Num(sensor_reset_share) << ": must be in [0, 1]\n";
  }
  positive("sensor_reset_cell_m", sensor_reset_cell_m, " (metres)");
  if (!(sensor_reset_heading_step > 0.0 && sensor_reset_heading_step <= 0.5 * kPi)) {
    out << p << "sensor_reset_heading_step = " << Num(sensor_reset_heading_step)
        << ": must be in (0, pi/2] (radians)\n";
  }
  if (sensor_reset_modes < 1) {
    out << p << "sensor_reset_modes = " << sensor_reset_modes << ": must be >= 1\n";
  }
  non_negative("sensor_reset_sigma_xy_m", sensor_reset_sigma_xy_m, " (metres)");
  non_negative("sensor_reset_sigma_yaw", sensor_reset_sigma_yaw, " (radians)");
  if (!(sensor_reset_peak_threshold > 0.0 && sensor_reset_peak_threshold <= 1.0)) {
    out << p << "sensor_reset_peak_threshold = " << Num(sensor_reset_peak_threshold)
        << ": must be in (0, 1]\n";
  }
  non_negative("sensor_reset_peak_separation", sensor_reset_peak_separation, " (radians)");
  if (sensor_reset_min_peaks < 2) {
    out << p << "sensor_reset_min_peaks = " << sensor_reset_min_peaks << ": must be >= 2\n";
  }
  positive("kld_epsilon", kld_epsilon, "");
  positive("kld_z", kld_z, "");
  positive("kld_bin_xy_m", kld_bin_xy_m, " (metres)");
  positive("kld_bin_yaw", kld_bin_yaw, " (radians)");
  if (kld_sampling &&
      (kld_min_particles < 1 || (num_particles > 0 && kld_min_particles > num_particles))) {
    out << p << "kld_min_particles = " << kld_min_particles << ": must be in [1, num_particles ("
        << num_particles << ")]\n";
  }
  positive("mode_cell_m", mode_cell_m, " (metres)");
  if (!(min_mode_mass > 0.0 && min_mode_mass <= 1.0)) {
    out << p << "min_mode_mass = " << Num(min_mode_mass) << ": must be in (0, 1]\n";
  }
  non_negative("mode_separation_m", mode_separation_m, " (metres)");
  return out.str();
}

// One observed heatmap prepared for per-particle lookups.
struct ParticleFilter::ObservedClass {
  int class_id = 0;
  int num_bins = 0;
  double bin_width = 0.0;
  int half_bins = 0;  // bump support, bins either side of the centre bin.
  const std::vector<double>* values = nullptr;
  // <z, g_delta> at delta = -pi + m * bin_width / kSubsamples; float halves the tables' cache
  // footprint (and their error, ~1e-6 of a peak, is far below the interpolation's).
  std::vector<float> correlation;
  std::vector<double> energy;  // |g_delta|^2 at the same offsets within one bin (periodic).
  double unit_energy = 1.0;    // E: |g|^2 of a bump centred on a bin.
  // Whether FastLogLikelihood applies: a bump's support (half_bins + 1 bins either side) is
  // below a quarter turn, so only neighbouring bumps overlap and a bump's tails do not meet.
  bool fast = true;
  // The bump g at offsets (o - 1 - reach) * bin_width / kSubsamples, o = 0 .. 2 reach + 2, where
  // reach = (half_bins + 1) * kSubsamples: zero at both spare ends.
  std::vector<double> kernel;
};

ParticleFilter::ParticleFilter(const ParticleFilterOptions& options, const ObjectMap& map,
                               std::mt19937_64 rng, std::optional<FloorPlan> floor_plan)
    : options_(options), map_(map), rng_(std::move(rng)), floor_plan_(std::move(floor_plan)) {
  std::string violations = options.Validate() + map.Validate();
  if (map.landmarks.empty()) {
    violations += "ObjectMap: no landmarks: the particle filter needs at least one\n";
  }
  if (map.landmarks.size() > 65535) {
    violations += "ObjectMap: " + std::to_string(map.landmarks.size()) +
                  " landmarks: the particle filter takes at most 65535\n";
  }
  ThrowIfInvalid(violations);

  landmarks_of_class_.assign(map_.class_names.size(), {});
  for (std::size_t i = 0; i < map_.landmarks.size(); ++i) {
    const Landmark& l = map_.landmarks[i];
    landmarks_of_class_[l.class_id - 1].push_back(static_cast<int>(i));
    landmark_x_.push_back(l.xyz_world.x());
    landmark_y_.push_back(l.xyz_world.y());
    const double dz = l.xyz_world.z() - options_.camera_height_m;
    landmark_dz2_.push_back(dz * dz);
  }
  if (floor_plan_) {
    sample_min_ = floor_plan_->floor_min();
    sample_max_ = floor_plan_->floor_max();
  } else {
    sample_min_ = sample_max_ = map_.landmarks.front().xyz_world.head<2>();
    for (const Landmark& l : map_.landmarks) {
      sample_min_ = sample_min_.cwiseMin(l.xyz_world.head<2>());
      sample_max_ = sample_max_.cwiseMax(l.xyz_world.head<2>());
    }
    sample_min_ -= Eigen::Vector2d::Constant(1.0);
    sample_max_ += Eigen::Vector2d::Constant(1.0);
  }
  const double cell = options_.visibility_cell_m;
  vis_cols_ = std::max(1, static_cast<int>(std::ceil((sample_max_.x() - sample_min_.x()) / cell)));
  vis_rows_ = std::max(1, static_cast<int>(std::ceil((sample_max_.y() - sample_min_.y()) / cell)));
  if (floor_plan_ && options_.occlusion_aware) BuildVisibility();
  BuildCandidates();
  tempering_scale_.resize(map_.landmarks.size() + 1);
  for (std::size_t n = 0; n < tempering_scale_.size(); ++n) {
    tempering_scale_[n] =
        options_.likelihood_gain /
        (options_.tempering_exponent > 0.0
             ? std::pow(std::max(1.0, static_cast<double>(n)), options_.tempering_exponent)
             : 1.0);
  }
  const bool injects = options_.injection_fraction > 0.0 || options_.injection_alpha_slow > 0.0;
  if (injects && options_.sensor_reset_share > 0.0) {
    GridLocalizerOptions grid;
    grid.cell_m = options_.sensor_reset_cell_m;
    grid.heading_step = options_.sensor_reset_heading_step;
    grid.max_range_m = options_.visibility_range_m;
    grid.num_runner_ups = options_.sensor_reset_modes - 1;
    grid.num_candidates = std::max(grid.num_candidates, options_.sensor_reset_modes);
    reset_grid_ =
        std::make_unique<GridLocalizer>(grid, map_, sample_min_, sample_max_, floor_plan_);
  }
  InitializeUniform();
}

void ParticleFilter::BuildCandidates() {
  const double cell = options_.visibility_cell_m;
  // A landmark farther (horizontally) than range + half a cell diagonal from a cell's centre is
  // out of range from every point of the cell.
  const double reach = options_.visibility_range_m + cell * std::sqrt(0.5) + 1e-9;
  const int num_classes = static_cast<int>(map_.class_names.size());
  const std::size_t num_landmarks = map_.landmarks.size();
  candidate_start_.assign(static_cast<std::size_t>(vis_cols_) * vis_rows_ * num_classes + 1, 0);
  candidates_.clear();
  for (int r = 0; r < vis_rows_; ++r) {
    for (int c = 0; c < vis_cols_; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * vis_cols_ + c;
      const double cx = sample_min_.x() + (c + 0.5) * cell;
      const double cy = sample_min_.y() + (r + 0.5) * cell;
      for (int cls = 0; cls < num_classes; ++cls) {
        candidate_start_[k * num_classes + cls] = static_cast<std::uint32_t>(candidates_.size());
        for (int l : landmarks_of_class_[cls]) {
          if (std::hypot(landmark_x_[l] - cx, landmark_y_[l] - cy) > reach) continue;
          if (!visible_.empty() && !visible_[k * num_landmarks + l]) continue;
          candidates_.push_back(static_cast<std::uint16_t>(l));
        }
      }
    }
  }
  candidate_start_.back() = static_cast<std::uint32_t>(candidates_.size());
}

void ParticleFilter::BuildVisibility() {
  const double cell = options_.visibility_cell_m;
  const int num_landmarks = static_cast<int>(map_.landmarks.size());
  visible_.assign(static_cast<std::size_t>(vis_cols_) * vis_rows_ * num_landmarks, 1);
  const double range = options_.visibility_range_m + cell;  // beyond range Phi is 0 anyway.
  // Heights above each class's map position that sight is tested to (see the options).
  std::vector<std::vector<double>> sight_heights(map_.class_names.size(),
                                                 {options_.landmark_sight_height_m});
  if (floor_plan_->has_occluder_layers()) {
    for (std::size_t k = 0; k < map_.class_extents.size(); ++k) {
      const VerticalExtent& e = map_.class_extents[k];
      const double h = e.top_m - e.bottom_m;
      sight_heights[k] = {e.bottom_m + 0.25 * h, e.bottom_m + 0.5 * h, e.bottom_m + 0.9 * h};
    }
  }
  for (int r = 0; r < vis_rows_; ++r) {
    for (int c = 0; c < vis_cols_; ++c) {
      const Eigen::Vector2d centre(sample_min_.x() + (c + 0.5) * cell,
                                   sample_min_.y() + (r + 0.5) * cell);
      const Eigen::Vector3d eye(centre.x(), centre.y(), options_.camera_height_m);
      for (int l = 0; l < num_landmarks; ++l) {
        const Landmark& landmark = map_.landmarks[l];
        if ((landmark.xyz_world.head<2>() - centre).norm() > range) continue;
        bool seen = false;
        for (double h : sight_heights[landmark.class_id - 1]) {
          seen =
              seen || floor_plan_->LineOfSight3d(eye, landmark.xyz_world + Eigen::Vector3d(0, 0, h),
                                                 options_.occlusion_end_clearance_m);
        }
        visible_[(static_cast<std::size_t>(r) * vis_cols_ + c) * num_landmarks + l] = seen;
      }
    }
  }
}

bool ParticleFilter::IsVisible(const Eigen::Vector2d& position, int landmark_index) const {
  const double dx = landmark_x_[landmark_index] - position.x();
  const double dy = landmark_y_[landmark_index] - position.y();
  const double range = options_.visibility_range_m;
  if (dx * dx + dy * dy + landmark_dz2_[landmark_index] > range * range) return false;
  if (visible_.empty()) return true;
  const double cell = options_.visibility_cell_m;
  const int c =
      std::clamp(static_cast<int>((position.x() - sample_min_.x()) / cell), 0, vis_cols_ - 1);
  const int r =
      std::clamp(static_cast<int>((position.y() - sample_min_.y()) / cell), 0, vis_rows_ - 1);
  return visible_[(static_cast<std::size_t>(r) * vis_cols_ + c) * map_.landmarks.size() +
                  landmark_index] != 0;
}

Eigen::Vector2d ParticleFilter::SamplePosition() {
  if (floor_plan_) return floor_plan_->SampleFree(rng_);
  std::uniform_real_distribution<double> ux(sample_min_.x(), sample_max_.x());
  std::uniform_real_distribution<double> uy(sample_min_.y(), sample_max_.y());
  const double x = ux(rng_);
  return {x, uy(rng_)};
}

void ParticleFilter::InitializeUniform() {
  const int n = options_.num_particles;
  x_.resize(n);
  y_.resize(n);
  yaw_.resize(n);
  log_w_.assign(n, 0.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = SamplePosition();
    x_[i] = p.x();
    y_[i] = p.y();
    yaw_[i] = heading(rng_);
  }
  w_slow_ = w_fast_ = 0.0;
}

void ParticleFilter::InitializeGaussian(const Pose2& T_world_robot, double sigma_xy_m,
                                        double sigma_yaw) {
  const int n = options_.num_particles;
  x_.resize(n);
  y_.resize(n);
  yaw_.resize(n);
  log_w_.assign(n, 0.0);
  std::normal_distribution<double> xy(0.0, std::max(0.0, sigma_xy_m));
  std::normal_distribution<double> turn(0.0, std::max(0.0, sigma_yaw));
  for (int i = 0; i < n; ++i) {
    x_[i] = T_world_robot.x + xy(rng_);
    y_[i] = T_world_robot.y + xy(rng_);
    yaw_[i] = WrapAngle(T_world_robot.yaw + turn(rng_));
  }
  w_slow_ = w_fast_ = 0.0;
}

void ParticleFilter::Predict(double v, double w, double dt) {
  if (!std::isfinite(v) || !std::isfinite(w) || !std::isfinite(dt) || dt < 0.0) {
    throw InputError("ParticleFilter::Predict(v " + Num(v) + ", w " + Num(w) + ", dt " + Num(dt) +
                     "): expected finite values and dt >= 0");
  }
  std::normal_distribution<double> noise(0.0, 1.0);
  const double sv = options_.sigma_v, sw = options_.sigma_w;
  for (int i = 0; i < num_particles(); ++i) {
    // Eq. 5 with v and w speeds over dt (see core/odometry.h).
    const double speed = v + sv * noise(rng_);
    const double turn = (w + sw * noise(rng_)) * dt;
    const double heading = yaw_[i] + 0.5 * turn;
    x_[i] += speed * dt * std::cos(heading);
    y_[i] += speed * dt * std::sin(heading);
    yaw_[i] = WrapAngle(yaw_[i] + turn);
  }
}

void ParticleFilter::PredictOdometry(const std::vector<OdometrySample>& readings) {
  for (std::size_t i = 1; i < readings.size(); ++i) {
    Predict(readings[i].v, readings[i].w, readings[i].timestamp - readings[i - 1].timestamp);
  }
}

std::vector<ParticleFilter::ObservedClass> ParticleFilter::Prepare(
    const std::vector<BearingHeatmap>& heatmaps) const {
  std::vector<Problem> problems;
  std::vector<bool> seen(map_.class_names.size(), false);
  for (std::size_t h = 0; h < heatmaps.size(); ++h) {
    const BearingHeatmap& heatmap = heatmaps[h];
    const std::string key = "heatmaps[" + std::to_string(h) + "]";
    if (heatmap.class_id < 1 || heatmap.class_id > static_cast<int>(map_.class_names.size())) {
      problems.push_back(
          {"", 0, key + ".class_id", std::to_string(heatmap.class_id),
           "a class of the map, in [1, " + std::to_string(map_.class_names.size()) + "]"});
      continue;
    }
    if (seen[heatmap.class_id - 1]) {
      problems.push_back({"", 0, key + ".class_id", std::to_string(heatmap.class_id),
                          "at most one heatmap per class"});
    }
    seen[heatmap.class_id - 1] = true;
    if (heatmap.num_bins() != heatmaps.front().num_bins() || heatmap.num_bins() < 1) {
      problems.push_back({"", 0, key + ".values", std::to_string(heatmap.num_bins()) + " bins",
                          "the same number of bins as heatmaps[0] (" +
                              std::to_string(heatmaps.front().num_bins()) + "), at least 1"});
    }
    for (double value : heatmap.values) {
      if (!(value >= 0.0 && value <= 1.0)) {
        problems.push_back({"", 0, key + ".values", Num(value), "every value in [0, 1]"});
        break;
      }
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));

  std::vector<ObservedClass> observed;
  const double sigma = options_.sigma;
  const double inv_two_sigma2 = 0.5 / (sigma * sigma);
  for (const BearingHeatmap& heatmap : heatmaps) {
    ObservedClass oc;
    oc.class_id = heatmap.class_id;
    oc.num_bins = heatmap.num_bins();
    oc.bin_width = kTwoPi / oc.num_bins;
    oc.half_bins =
        std::min(oc.num_bins / 2, static_cast<int>(std::ceil(kBumpSigmas * sigma / oc.bin_width)));
    oc.values = &heatmap.values;
    const int n = oc.num_bins;
    const double step = oc.bin_width / kSubsamples;
    // Energy within one bin's offsets (the same for every bin).
    oc.energy.resize(kSubsamples + 1);
    for (int m = 0; m <= kSubsamples; ++m) {
      const double delta = -kPi + 0.5 * oc.bin_width + m * step;  // from bin 0's centre.
      double e = 0.0;
      for (int k = -oc.half_bins - 1; k <= oc.half_bins + 1; ++k) {
        const double d = (0.5 + k) * oc.bin_width - kPi - delta;
        const double g = std::exp(-d * d * inv_two_sigma2);
        e += g * g;
      }
      oc.energy[m] = e;
    }
    oc.unit_energy = oc.energy[0];
    oc.fast = 4.0 * (oc.half_bins + 1) * oc.bin_width < kTwoPi;
    // Scatter each bin's value times the kernel into a table extended by the reach on both
    // sides (a plain multiply-add the compiler vectorises), then fold the ends over. Sparse
    // heatmaps (hard detections) skip their zero bins.
    const int reach = (oc.half_bins + 1) * kSubsamples;
    const int table_size = n * kSubsamples;
    // One spare entry past each end for interpolation at the support's edges.
    oc.kernel.assign(2 * reach + 3, 0.0);
    for (int o = -reach; o <= reach; ++o) {
      oc.kernel[o + reach + 1] = std::exp(-(o * step) * (o * step) * inv_two_sigma2);
    }
    const std::vector<float> kernel(oc.kernel.begin() + 1, oc.kernel.end() - 1);
    std::vector<float> extended(static_cast<std::size_t>(table_size) + 2 * reach + 1, 0.0f);
    for (int b = 0; b < n; ++b) {
      const float z = static_cast<float>(heatmap.values[b]);
      if (z == 0.0f) continue;
      // Extended index of table entry (bin b's centre - reach) + reach.
      float* out = &extended[b * kSubsamples + kSubsamples / 2];
      for (int o = 0; o <= 2 * reach; ++o) out[o] += z * kernel[o];
    }
    oc.correlation.assign(table_size, 0.0f);
    int m = table_size - reach % table_size;  // table index of extended[0].
    if (m == table_size) m = 0;
    for (float value : extended) {
      oc.correlation[m] += value;
      if (++m == table_size) m = 0;
    }
    observed.push_back(std::move(oc));
  }
  return observed;
}

double ParticleFilter::Combine(double s, double e, int n) const {
  if (options_.weight_model == WeightModel::kInnerProduct) {
    return std::log(options_.inner_product_floor + s);
  }
  const std::size_t k = std::min<std::size_t>(std::max(n, 0), tempering_scale_.size() - 1);
  return tempering_scale_[k] * (2.0 * s - e);
}

// Eq. 7's max over a class's bumps equals, for bumps of one width, the nearest bump at each
// bin. So s and e are the sums of every bump's own inner products (table lookups), minus, for
// each pair of neighbouring bumps closer than their two supports, each bump's part beyond the
// midpoint, where its neighbour is the max. Only those overlap bins are evaluated.
double ParticleFilter::FastLogLikelihood(double x, double y, double yaw,
                                         const std::vector<ObservedClass>& observed) const {
  const double range2 = options_.visibility_range_m * options_.visibility_range_m;
  const std::size_t num_landmarks = map_.landmarks.size();
  const int num_classes = static_cast<int>(map_.class_names.size());
  const double cell = options_.visibility_cell_m;
  const double fx = (x - sample_min_.x()) / cell, fy = (y - sample_min_.y()) / cell;
  // Inside the grid: the cell's candidate lists. Outside (a particle driven off the sampled
  // area): every instance, with the nearest cell's visibility.
  const bool inside = fx >= 0.0 && fy >= 0.0 && fx < vis_cols_ && fy < vis_rows_;
  const int col = std::clamp(static_cast<int>(fx), 0, vis_cols_ - 1);
  const int row = std::clamp(static_cast<int>(fy), 0, vis_rows_ - 1);
  const std::size_t cell_index = static_cast<std::size_t>(row) * vis_cols_ + col;
  const unsigned char* vis_row = visible_.empty() ? nullptr : &visible_[cell_index * num_landmarks];
  double s = 0.0, e = 0.0;
  int n = 0;
  // Inside: the bearing and range test of every candidate of the cell at once, in float.
  constexpr int kMaxCandidates = 512;
  alignas(16) float cand_bearing[kMaxCandidates];
  alignas(16) std::int32_t cand_in_range[kMaxCandidates];
  std::uint32_t first_candidate = 0;
  bool vectorised = false;
  if (inside) {
    first_candidate = candidate_start_[cell_index * num_classes];
    const int m = static_cast<int>(candidate_start_[(cell_index + 1) * num_classes]) -
                  static_cast<int>(first_candidate);
    if (m <= kMaxCandidates) {
      vectorised = true;
      // Gathered from the (small, cache-resident) landmark arrays, offsets in double first so
      // float keeps millimetres anywhere on the floor.
      alignas(16) float cdx[kMaxCandidates], cdy[kMaxCandidates], cdz2[kMaxCandidates];
      const std::uint16_t* list = &candidates_[first_candidate];
      for (int j = 0; j < m; ++j) {
        const int l = list[j];
        cdx[j] = static_cast<float>(landmark_x_[l] - x);
        cdy[j] = static_cast<float>(landmark_y_[l] - y);
        cdz2[j] = static_cast<float>(landmark_dz2_[l]);
      }
      const float yawf = static_cast<float>(yaw);
      const float range2f = static_cast<float>(range2);
      constexpr float kPif = 3.14159265358979f, kTwoPif = 6.28318530717959f;
      for (int j = 0; j < m; ++j) {
        const float dx = cdx[j], dy = cdy[j];
        cand_in_range[j] = dx * dx + dy * dy + cdz2[j] <= range2f ? 1 : 0;
        float b = internal::FastAtan2f(dy, dx) - yawf;
        b -= b >= kPif ? kTwoPif : 0.0f;
        b += b < -kPif ? kTwoPif : 0.0f;
        cand_bearing[j] = b;
      }
    }
  }
  double bearings[64];
  for (const ObservedClass& oc : observed) {
    const int cls = oc.class_id - 1;
    int count = 0;
    // More than 64 visible instances of a class: the rest are ignored; no shipped map comes close.
    auto consider = [&](int l) {
      const double dx = landmark_x_[l] - x, dy = landmark_y_[l] - y;
      if (dx * dx + dy * dy + landmark_dz2_[l] > range2) return;
      bearings[count++] = WrapNear(FastAtan2(dy, dx) - yaw);
    };
    if (vectorised) {
      const std::size_t k = cell_index * num_classes + cls;
      const int end = static_cast<int>(candidate_start_[k + 1] - first_candidate);
      // Branch-free: in-range flags are unpredictable.
      for (int j = static_cast<int>(candidate_start_[k] - first_candidate); j < end && count < 64;
           ++j) {
        bearings[count] = cand_bearing[j];
        count += cand_in_range[j];
      }
    } else if (inside) {
      const std::size_t k = cell_index * num_classes + cls;
      const std::uint32_t end = candidate_start_[k + 1];
      for (std::uint32_t j = candidate_start_[k]; j < end && count < 64; ++j) {
        consider(candidates_[j]);
      }
    } else {
      for (int l : landmarks_of_class_[cls]) {
        if (count == 64) break;
        if (vis_row && !vis_row[l]) continue;
        consider(l);
      }
    }
    if (count == 0) continue;
    n += count;
    const double w = oc.bin_width;
    const double table_scale = kSubsamples / w;
    const int table_size = oc.num_bins * kSubsamples;
    for (int k = 0; k < count; ++k) {
      // bearing in [-pi, pi): table position t in [0, table_size].
      const double t = (bearings[k] + kPi) * table_scale;
      int i0 = static_cast<int>(t);
      const double f = t - i0;
      if (i0 >= table_size) i0 -= table_size;
      const int i1 = i0 + 1 == table_size ? 0 : i0 + 1;
      s += oc.correlation[i0] + f * (oc.correlation[i1] - oc.correlation[i0]);
      // Energy is periodic in the offset from a bin centre (table index b * M + M / 2).
      const unsigned j = static_cast<unsigned>(i0 + kSubsamples / 2) % kSubsamples;
      e += oc.energy[j] + f * (oc.energy[j + 1] - oc.energy[j]);
    }
    if (count == 1) continue;
    // Insertion sort: a handful of bearings.
    for (int k = 1; k < count; ++k) {
      const double v = bearings[k];
      int m = k - 1;
      while (m >= 0 && bearings[m] > v) {
        bearings[m + 1] = bearings[m];
        --m;
      }
      bearings[m + 1] = v;
    }
    const double reach = (oc.half_bins + 1) * w;
    const std::vector<double>& z = *oc.values;
    const int bins = oc.num_bins;
    const double* kernel = oc.kernel.data();
    const double kernel_scale = kSubsamples / w;
    const double kernel_centre = (oc.half_bins + 1) * kSubsamples + 1;
    const int kernel_last = static_cast<int>(oc.kernel.size()) - 2;
    // Subtracts bump `centre`'s products on bins first..last (unwrapped indices); g from the
    // kernel table, interpolated (relative error ~5e-5 of the peak), so no exp per bin.
    auto subtract = [&](double centre, int first, int last) {
      if (last < first) return;
      const double u = (-kPi + (first + 0.5) * w - centre) * kernel_scale + kernel_centre;
      int o = static_cast<int>(u);
      const double f = u - o;
      // first is within a turn of [0, bins).
      int bin = first < 0 ? first + bins : (first >= bins ? first - bins : first);
      for (int k = first; k <= last; ++k, o += kSubsamples) {
        const int oo = std::clamp(o, 0, kernel_last);
        const double g = kernel[oo] + f * (kernel[oo + 1] - kernel[oo]);
        s -= z[bin] * g;
        e -= g * g;
        if (++bin == bins) bin = 0;
      }
    };
    const double to_index = 1.0 / w;
    for (int k = 0; k < count; ++k) {
      const double a = bearings[k];
      const double b = k + 1 < count ? bearings[k + 1] : bearings[0] + kTwoPi;
      if (b - a >= 2.0 * reach) continue;
      const double mid = 0.5 * (a + b);
      // Bin centres -pi + (i + 0.5) w: a's excess is centres in (mid, a + reach], b's in
      // [b - reach, mid].
      const double u_mid = (mid + kPi) * to_index - 0.5;
      const int mid_bin = FloorToInt(u_mid);
      subtract(a, mid_bin + 1, FloorToInt((a + reach + kPi) * to_index - 0.5));
      subtract(b, -FloorToInt(-((b - reach + kPi) * to_index - 0.5)), mid_bin);
    }
  }
  const double unit = observed.empty() ? 1.0 : observed.front().unit_energy;
  double log_likelihood = Combine(s / unit, e / unit, n);
  if (floor_plan_ && !floor_plan_->IsFree({x, y})) log_likelihood -= options_.occupied_log_penalty;
  return log_likelihood;
}

double ParticleFilter::NaiveLogLikelihood(double x, double y, double yaw,
                                          const std::vector<BearingHeatmap>& heatmaps) const {
  const double inv_two_sigma2 = 0.5 / (options_.sigma * options_.sigma);
  double s = 0.0, e = 0.0, unit = 1.0;
  int n = 0;
  for (std::size_t h = 0; h < heatmaps.size(); ++h) {
    const BearingHeatmap& z = heatmaps[h];
    const int bins = z.num_bins();
    if (h == 0) {
      unit = 0.0;
      for (int b = 0; b < bins; ++b) {
        const double d = AngleDifference(z.BearingOfBin(b), z.BearingOfBin(0));
        unit += std::exp(-2.0 * d * d * inv_two_sigma2);
      }
    }
    std::vector<double> bearings;
    for (int l : landmarks_of_class_[z.class_id - 1]) {
      if (IsVisible({x, y}, l))
        bearings.push_back(Pose2{x, y, yaw}.BearingTo({landmark_x_[l], landmark_y_[l]}));
    }
    n += static_cast<int>(bearings.size());
    for (int b = 0; b < bins && !bearings.empty(); ++b) {
      double g = 0.0;
      for (double bearing : bearings) {
        const double d = AngleDifference(z.BearingOfBin(b), bearing);
        g = std::max(g, std::exp(-d * d * inv_two_sigma2));
      }
      s += z.values[b] * g;
      e += g * g;
    }
  }
  double log_likelihood = Combine(s / unit, e / unit, n);
  if (floor_plan_ && !floor_plan_->IsFree({x, y})) log_likelihood -= options_.occupied_log_penalty;
  return log_likelihood;
}

void ParticleFilter::ComputeLogLikelihoods(const std::vector<BearingHeatmap>& heatmaps,
                                           const std::vector<ObservedClass>& observed,
                                           double* out) const {
  bool fast = true;
  for (const ObservedClass& oc : observed) fast = fast && oc.fast;
  const int n = num_particles();
  if (!fast) {
    for (int i = 0; i < n; ++i) out[i] = NaiveLogLikelihood(x_[i], y_[i], yaw_[i], heatmaps);
    return;
  }
  // Visit the particles cell by cell (a counting sort on a coarse grid): the cells' candidate
  // lists and visibility rows are then read in order instead of at random across megabytes.
  const int cells = vis_cols_ * vis_rows_;
  std::vector<int>&start = scratch_cell_start_, &order = scratch_order_;
  start.assign(cells + 2, 0);
  order.resize(n);
  const double inv_cell = 1.0 / options_.visibility_cell_m;
  auto cell_of = [&](int i) {
    const double fx = (x_[i] - sample_min_.x()) * inv_cell,
                 fy = (y_[i] - sample_min_.y()) * inv_cell;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < vis_cols_ && fy < vis_rows_)) return cells;
    return static_cast<int>(fy) * vis_cols_ + static_cast<int>(fx);
  };
  for (int i = 0; i < n; ++i) ++start[cell_of(i) + 1];
  for (int c = 0; c <= cells; ++c) start[c + 1] += start[c];
  for (int i = 0; i < n; ++i) order[start[cell_of(i)]++] = i;
  for (int j = 0; j < n; ++j) {
    const int i = order[j];
    out[i] = FastLogLikelihood(x_[i], y_[i], yaw_[i], observed);
  }
}

std::vector<double> ParticleFilter::LogLikelihoods(const std::vector<BearingHeatmap>& heatmaps,
                                                   LikelihoodImplementation implementation) const {
  const std::vector<ObservedClass> observed = Prepare(heatmaps);
  std::vector<double> result(num_particles());
  if (implementation == LikelihoodImplementation::kFast) {
    ComputeLogLikelihoods(heatmaps, observed, result.data());
  } else {
    for (int i = 0; i < num_particles(); ++i)
      result[i] = NaiveLogLikelihood(x_[i], y_[i], yaw_[i], heatmaps);
  }
  return result;
}

double ParticleFilter::LogLikelihoodAt(const Pose2& T_world_robot,
                                       const std::vector<BearingHeatmap>& heatmaps) const {
  Prepare(heatmaps);
  return NaiveLogLikelihood(T_world_robot.x, T_world_robot.y, T_world_robot.yaw, heatmaps);
}

BearingHeatmap ParticleFilter::ExpectedHeatmap(const Pose2& T_world_robot, int class_id,
                                               int num_bins) const {
  if (class_id < 1 || class_id > static_cast<int>(map_.class_names.size()) || num_bins < 1) {
    throw InputError("ParticleFilter::ExpectedHeatmap(class " + std::to_string(class_id) + ", " +
                     std::to_string(num_bins) + " bins): expected a class of the map and " +
                     "at least 1 bin");
  }
  BearingHeatmap heatmap(class_id, num_bins);
  const double inv_two_sigma2 = 0.5 / (options_.sigma * options_.sigma);
  for (int l : landmarks_of_class_[class_id - 1]) {
    if (!IsVisible({T_world_robot.x, T_world_robot.y}, l)) continue;
    const double bearing = T_world_robot.BearingTo({landmark_x_[l], landmark_y_[l]});
    for (int b = 0; b < num_bins; ++b) {
      const double d = AngleDifference(heatmap.BearingOfBin(b), bearing);
      heatmap.values[b] = std::max(heatmap.values[b], std::exp(-d * d * inv_two_sigma2));
    }
  }
  return heatmap;
}

ParticleFilterSummary ParticleFilter::Update(const std::vector<BearingHeatmap>& heatmaps) {
  const Clock::time_point start = Clock::now();
  const std::vector<ObservedClass> observed = Prepare(heatmaps);
  const int n = num_particles();
  std::vector<double>& log_likelihood = scratch_log_likelihood_;
  log_likelihood.resize(n);
  ComputeLogLikelihoods(heatmaps, observed, log_likelihood.data());
  ParticleFilterSummary summary;
  summary.weight_ms = MsSince(start);

  // Average likelihood for augmented MCL, weighted by the prior weights (Thrun et al. 8.3.5),
  // in logs: log(sum_i p_i l_i / sum_i p_i) with p_i = exp(log_w_i - max_prior), and
  // sum_i p_i l_i = exp(max_log - max_prior) * sum_i w_i for the new relative weights w_i.
  double max_prior = log_w_[0], min_prior = log_w_[0];
  for (int i = 1; i < n; ++i) {
    max_prior = std::max(max_prior, log_w_[i]);
    min_prior = std::min(min_prior, log_w_[i]);
  }
  double prior_sum = n;  // equal prior weights (after resampling): no exp needed.
  if (min_prior != max_prior) {
    prior_sum = 0.0;
    for (int i = 0; i < n; ++i) prior_sum += std::exp(log_w_[i] - max_prior);
  }
  double max_log = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    log_w_[i] += log_likelihood[i];
    max_log = std::max(max_log, log_w_[i]);
  }
  std::vector<double>& w = scratch_weight_;
  w.resize(n);
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    log_w_[i] -= max_log;  // keeps exp() in range; weights are relative.
    w[i] = std::exp(log_w_[i]);
    sum += w[i];
    sum2 += w[i] * w[i];
  }
  // Relative to a pose explaining the observation exactly (s = e = observed energy, about
  // the number of objects seen), capped so the running means stay finite for any gain.
  double observed_energy = 0.0;
  for (const BearingHeatmap& h : heatmaps) {
    for (double v : h.values) observed_energy += v * v;
  }
  if (!observed.empty()) observed_energy /= observed.front().unit_energy;
  const double reference_log_likelihood =
      Combine(observed_energy, observed_energy,
              std::max(1, static_cast<int>(std::lround(observed_energy))));
  const double average_likelihood = std::exp(std::min(
      300.0, max_log - max_prior + std::log(sum) - std::log(prior_sum) - reference_log_likelihood));
  if (options_.injection_alpha_slow > 0.0) {
    if (w_slow_ == 0.0) w_slow_ = w_fast_ = average_likelihood;
    w_slow_ += options_.injection_alpha_slow * (average_likelihood - w_slow_);
    w_fast_ += options_.injection_alpha_fast * (average_likelihood - w_fast_);
  }
  summary.effective_sample_size = sum * sum / sum2;
  // Modes are taken before resampling: the weighted cloud is the posterior.
  ParticleFilterSummary modes = SummarizeWeights(w, sum);
  summary.estimate = modes.estimate;
  summary.num_modes = modes.num_modes;
  summary.modes = std::move(modes.modes);
  const bool adaptive_injection = options_.injection_alpha_slow > 0.0 && w_slow_ > 0.0 &&
                                  (1.0 - w_fast_ / w_slow_) * options_.num_particles >= 1.0;
  if (summary.effective_sample_size < options_.resample_ess_fraction * n || adaptive_injection) {
    ResampleWeights(w, sum, options_.num_particles, &heatmaps);
    summary.resampled = true;
    summary.num_injected = last_injected_;
    summary.num_sensor_reset = last_sensor_reset_;
  }
  summary.num_particles = num_particles();
  summary.total_ms = MsSince(start);
  return summary;
}

void ParticleFilter::Resample(int count) {
  const int n = num_particles();
  const double max_log = *std::max_element(log_w_.begin(), log_w_.end());
  std::vector<double> w(n);
  double total = 0.0;
  for (int i = 0; i < n; ++i) total += (w[i] = std::exp(log_w_[i] - max_log));
  ResampleWeights(w, total, count, nullptr);
}

double ParticleFilter::InjectionFraction() const {
  double inject = options_.injection_fraction;
  if (options_.injection_alpha_slow > 0.0 && w_slow_ > 0.0) {
    inject = std::max(inject, 1.0 - w_fast_ / w_slow_);
  }
  return std::clamp(inject, 0.0, 1.0);
}

int ParticleFilter::AppendSensorReset(const std::vector<BearingHeatmap>& heatmaps, int count) {
  LabelledBearings peaks;
  for (const BearingHeatmap& h : heatmaps) {
    const LabelledBearings p = PeaksOfHeatmap(h, options_.sensor_reset_peak_threshold,
                                              options_.sensor_reset_peak_separation);
    peaks.insert(peaks.end(), p.begin(), p.end());
  }
  if (static_cast<int>(peaks.size()) < options_.sensor_reset_min_peaks) return 0;
  const GridLocalizerResult located = reset_grid_->Locate(peaks);
  std::vector<Pose2> modes = {located.best.pose};
  for (const GridPose& g : located.runner_ups) modes.push_back(g.pose);
  std::normal_distribution<double> xy(0.0, 1.0);
  for (int m = 0; m < count; ++m) {
    const Pose2& mode = modes[m % modes.size()];
    double x = mode.x, y = mode.y;
    // A few tries to land on the free floor; the mode itself (free by construction) after.
    for (int attempt = 0; attempt < 4; ++attempt) {
      const double tx = mode.x + options_.sensor_reset_sigma_xy_m * xy(rng_);
      const double ty = mode.y + options_.sensor_reset_sigma_xy_m * xy(rng_);
      if (!floor_plan_ || floor_plan_->IsFree({tx, ty})) {
        x = tx;
        y = ty;
        break;
      }
    }
    next_x_.push_back(x);
    next_y_.push_back(y);
    next_yaw_.push_back(WrapAngle(mode.yaw + options_.sensor_reset_sigma_yaw * xy(rng_)));
  }
  return count;
}

void ParticleFilter::ResampleWeights(const std::vector<double>& w, double total, int count,
                                     const std::vector<BearingHeatmap>* heatmaps) {
  const int n = num_particles();
  std::vector<double>& cumulative = scratch_cumulative_;
  cumulative.resize(n);
  double running = 0.0;
  for (int i = 0; i < n; ++i) cumulative[i] = (running += w[i]);
  total = running;
  const double inject = InjectionFraction();
  std::vector<double>&nx = next_x_, &ny = next_y_, &nyaw = next_yaw_;
  nx.clear();
  ny.clear();
  nyaw.clear();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (options_.kld_sampling) {
    // Multinomial draws until the KLD bound for the bins filled so far is met.
    std::unordered_set<long long> bins;
    const int max_count = options_.num_particles;
    int needed = options_.kld_min_particles;
    while (static_cast<int>(nx.size()) < max_count && (static_cast<int>(nx.size()) < needed)) {
      const double u = unit(rng_) * total;
      const int i = static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), u) -
                                     cumulative.begin());
      const int j = std::min(i, n - 1);
      nx.push_back(x_[j]);
      ny.push_back(y_[j]);
      nyaw.push_back(yaw_[j]);
      const long long bx = static_cast<long long>(std::floor(x_[j] / options_.kld_bin_xy_m));
      const long long by = static_cast<long long>(std::floor(y_[j] / options_.kld_bin_xy_m));
      const long long bt =
          static_cast<long long>(std::floor((yaw_[j] + kPi) / options_.kld_bin_yaw));
      if (bins.insert(((bx & 0xFFFFF) << 40) | ((by & 0xFFFFF) << 20) | (bt & 0xFFFFF)).second) {
        const int k = static_cast<int>(bins.size());
        if (k > 1) {
          const double a = 2.0 / (9.0 * (k - 1));
          const double c = 1.0 - a + std::sqrt(a) * options_.kld_z;
          needed = std::max(
              options_.kld_min_particles,
              static_cast<int>(std::ceil((k - 1) / (2.0 * options_.kld_epsilon) * c * c * c)));
        }
      }
    }
    count = static_cast<int>(nx.size());
  }
  const int injected = static_cast<int>(std::lround(inject * count));
  if (!options_.kld_sampling) {
    // Low-variance (systematic) resampling: one uniform offset, count evenly spaced pointers.
    const int kept = count - injected;
    const double spacing = total / std::max(1, kept);
    const double offset = unit(rng_) * spacing;
    int i = 0;
    for (int m = 0; m < kept; ++m) {
      const double u = offset + m * spacing;
      while (i < n - 1 && cumulative[i] < u) ++i;
      nx.push_back(x_[i]);
      ny.push_back(y_[i]);
      nyaw.push_back(yaw_[i]);
    }
  } else {
    nx.resize(count - injected);
    ny.resize(count - injected);
    nyaw.resize(count - injected);
  }
  int sensor_reset = 0;
  if (reset_grid_ && heatmaps && injected > 0) {
    sensor_reset = AppendSensorReset(
        *heatmaps, static_cast<int>(std::lround(options_.sensor_reset_share * injected)));
  }
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int m = sensor_reset; m < injected; ++m) {
    const Eigen::Vector2d p = SamplePosition();
    nx.push_back(p.x());
    ny.push_back(p.y());
    nyaw.push_back(heading(rng_));
  }
  x_.swap(nx);
  y_.swap(ny);
  yaw_.swap(nyaw);
  log_w_.assign(x_.size(), 0.0);
  last_injected_ = injected;
  last_sensor_reset_ = sensor_reset;
}

ParticleFilterSummary ParticleFilter::Summarize() const {
  const int n = num_particles();
  const double max_log = *std::max_element(log_w_.begin(), log_w_.end());
  std::vector<double> w(n);
  double total = 0.0;
  for (int i = 0; i < n; ++i) total += (w[i] = std::exp(log_w_[i] - max_log));
  return SummarizeWeights(w, total);
}

ParticleFilterSummary ParticleFilter::SummarizeWeights(const std::vector<double>& w,
                                                       double total) const {
  ParticleFilterSummary summary;
  const int n = num_particles();
  summary.num_particles = n;
  double total2 = 0.0;
  for (int i = 0; i < n; ++i) total2 += w[i] * w[i];
  summary.effective_sample_size = total * total / total2;
  const double cell = options_.mode_cell_m;
  const int cols =
      std::max(1, static_cast<int>(std::ceil((sample_max_.x() - sample_min_.x()) / cell)));
  const int rows =
      std::max(1, static_cast<int>(std::ceil((sample_max_.y() - sample_min_.y()) / cell)));
  std::vector<double> mass(static_cast<std::size_t>(cols) * rows, 0.0);
  // Multiplications, not divisions: three divides per particle were most of this function.
  const double inv_cell = 1.0 / cell, inv_total = 1.0 / total;
  for (int i = 0; i < n; ++i) {
    const int c = std::clamp(FloorToInt((x_[i] - sample_min_.x()) * inv_cell), 0, cols - 1);
    const int r = std::clamp(FloorToInt((y_[i] - sample_min_.y()) * inv_cell), 0, rows - 1);
    mass[static_cast<std::size_t>(r) * cols + c] += w[i] * inv_total;
  }
  std::vector<double> box(mass.size(), 0.0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      double sum = 0.0;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr >= 0 && cc >= 0 && rr < rows && cc < cols)
            sum += mass[static_cast<std::size_t>(rr) * cols + cc];
        }
      }
      box[static_cast<std::size_t>(r) * cols + c] = sum;
    }
  }
  // Local maxima of the box mass (ties go to the lower index so a plateau gives one).
  std::vector<int> peaks;
  int best_cell = 0;
  for (int idx = 0; idx < rows * cols; ++idx) {
    if (box[idx] > box[best_cell]) best_cell = idx;
    if (box[idx] < options_.min_mode_mass) continue;
    const int r = idx / cols, c = idx % cols;
    bool is_max = true;
    for (int dr = -1; dr <= 1 && is_max; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if ((dr == 0 && dc == 0) || rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
        const int other = rr * cols + cc;
        if (box[other] > box[idx] || (box[other] == box[idx] && other < idx)) {
          is_max = false;
          break;
        }
      }
    }
    if (is_max) peaks.push_back(idx);
  }
  std::sort(peaks.begin(), peaks.end(), [&](int a, int b) { return box[a] > box[b]; });
  auto centre_of = [&](int idx) {
    return Eigen::Vector2d(sample_min_.x() + (idx % cols + 0.5) * cell,
                           sample_min_.y() + (idx / cols + 0.5) * cell);
  };
  std::vector<Eigen::Vector2d> kept_centres;
  auto mode_at = [&](const Eigen::Vector2d& centre) {
    const double radius = std::max(0.5 * options_.mode_separation_m, 1.5 * cell);
    double sw = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const double dx = x_[i] - centre.x(), dy = y_[i] - centre.y();
      if (dx * dx + dy * dy > radius * radius) continue;
      sw += w[i];
      sx += w[i] * x_[i];
      sy += w[i] * y_[i];
      sc += w[i] * std::cos(yaw_[i]);
      ss += w[i] * std::sin(yaw_[i]);
      ++count;
    }
    PoseMode mode;
    if (sw > 0.0)
      mode.pose = Pose2{sx / sw, sy / sw, WrapAngle(std::atan2(ss, sc))};
    else
      mode.pose = Pose2{centre.x(), centre.y(), 0.0};
    mode.mass = sw / total;
    mode.num_particles = count;
    return mode;
  };
  for (int idx : peaks) {
    const Eigen::Vector2d centre = centre_of(idx);
    bool far = true;
    for (const Eigen::Vector2d& k : kept_centres) {
      if ((k - centre).norm() < options_.mode_separation_m) far = false;
    }
    if (!far) continue;
    kept_centres.push_back(centre);
    summary.modes.push_back(mode_at(centre));
  }
  std::sort(summary.modes.begin(), summary.modes.end(),
            [](const PoseMode& a, const PoseMode& b) { return a.mass > b.mass; });
  summary.num_modes = static_cast<int>(summary.modes.size());
  summary.estimate =
      summary.modes.empty() ? mode_at(centre_of(best_cell)).pose : summary.modes.front().pose;
  return summary;
}

std::vector<Pose2> ParticleFilter::Poses() const {
  std::vector<Pose2> poses(num_particles());
  for (int i = 0; i < num_particles(); ++i) poses[i] = Pose2{x_[i], y_[i], yaw_[i]};
  return poses;
}

std::vector<double> ParticleFilter::Weights() const {
  const double max_log = *std::max_element(log_w_.begin(), log_w_.end());
  std::vector<double> w(num_particles());
  double total = 0.0;
  for (int i = 0; i < num_particles(); ++i) total += (w[i] = std::exp(log_w_[i] - max_log));
  for (double& v : w) v /= total;
  return w;
}

void ParticleFilter::SetParticles(const std::vector<Pose2>& poses,
                                  const std::vector<double>& weights) {
  double total = 0.0;
  bool valid = poses.size() == weights.size() && !poses.empty();
  for (double w : weights) {
    valid = valid && std::isfinite(w) && w >= 0.0;
    total += w;
  }
  if (!valid || !(total > 0.0)) {
    throw InputError("ParticleFilter::SetParticles(" + std::to_string(poses.size()) + " poses, " +
                     std::to_string(weights.size()) +
                     " weights): expected equal non-zero sizes and finite weights >= 0 with a "
                     "positive sum");
  }
  const std::size_t n = poses.size();
  x_.resize(n);
  y_.resize(n);
  yaw_.resize(n);
  log_w_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] = poses[i].x;
    y_[i] = poses[i].y;
    yaw_[i] = poses[i].yaw;
    log_w_[i] =
        weights[i] > 0.0 ? std::log(weights[i] / total) : -std::numeric_limits<double>::infinity();
  }
}

}  // namespace semloc::localization

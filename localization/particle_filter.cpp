#include "localization/particle_filter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/angles.h"
#include "core/error.h"
#include "localization/internal/format.h"
#include "localization/internal/likelihood_modes.h"
#include "localization/internal/motion.h"

namespace semloc::localization {
namespace {

using internal::Num;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string CheckInputs(const ParticleFilterOptions& options, const ObjectMap& map) {
  std::string violations = options.Validate() + map.Validate();
  if (map.landmarks.empty()) {
    violations += "ObjectMap: no landmarks: the particle filter needs at least one\n";
  }
  if (map.landmarks.size() > 65535) {
    violations += "ObjectMap: " + std::to_string(map.landmarks.size()) +
                  " landmarks: the particle filter takes at most 65535\n";
  }
  return violations;
}

// Relative weights exp(log_w - max) and their sum.
double RelativeWeights(const std::vector<double>& log_w, std::vector<double>& w) {
  const int n = static_cast<int>(log_w.size());
  const double max_log = *std::max_element(log_w.begin(), log_w.end());
  w.resize(n);
  double total = 0.0;
  for (int i = 0; i < n; ++i) total += (w[i] = std::exp(log_w[i] - max_log));
  return total;
}

}  // namespace

ParticleFilter::ParticleFilter(const ParticleFilterOptions& options, const ObjectMap& map,
                               std::mt19937_64 rng, std::optional<FloorPlan> floor_plan)
    : options_(options), map_(map), rng_(std::move(rng)), floor_plan_(std::move(floor_plan)) {
  ThrowIfInvalid(CheckInputs(options, map));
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
  visibility_ = internal::VisibilityTable(options_.visibility, map_, sample_min_, sample_max_,
                                          floor_plan_ptr());
  likelihood_ =
      internal::LikelihoodModel(options_.likelihood, static_cast<int>(map_.landmarks.size()));
  mcl_ = internal::AugmentedMcl(options_.injection);
  if ((options_.injection.enabled() && options_.sensor_reset.share > 0.0) ||
      options_.sensor_reset.initial_share > 0.0) {
    sensor_reset_.emplace(options_.sensor_reset, options_.visibility.range_m, map_, sample_min_,
                          sample_max_, floor_plan_);
  }
  InitializeUniform();
}

bool ParticleFilter::IsVisible(const Eigen::Vector2d& position, int landmark_index) const {
  return visibility_.IsVisible(position, landmark_index);
}

Eigen::Vector2d ParticleFilter::SamplePosition() {
  if (floor_plan_) return floor_plan_->SampleFree(rng_);
  std::uniform_real_distribution<double> ux(sample_min_.x(), sample_max_.x());
  std::uniform_real_distribution<double> uy(sample_min_.y(), sample_max_.y());
  const double x = ux(rng_);
  return {x, uy(rng_)};
}

void ParticleFilter::InitializeUniform() {
  const int n = std::max(options_.num_particles, options_.initial_particles);
  poses_.Resize(n);
  log_w_.assign(n, 0.0);
  uniform_pending_ = true;
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = SamplePosition();
    poses_.x[i] = p.x();
    poses_.y[i] = p.y();
    poses_.yaw[i] = heading(rng_);
  }
  mcl_.Reset();
}

void ParticleFilter::InitializeGaussian(const Pose2& T_world_robot, double sigma_xy_m,
                                        double sigma_yaw) {
  const int n = options_.num_particles;
  poses_.Resize(n);
  log_w_.assign(n, 0.0);
  uniform_pending_ = false;
  std::normal_distribution<double> xy(0.0, std::max(0.0, sigma_xy_m));
  std::normal_distribution<double> turn(0.0, std::max(0.0, sigma_yaw));
  for (int i = 0; i < n; ++i) {
    poses_.x[i] = T_world_robot.x + xy(rng_);
    poses_.y[i] = T_world_robot.y + xy(rng_);
    poses_.yaw[i] = WrapAngle(T_world_robot.yaw + turn(rng_));
  }
  mcl_.Reset();
}

void ParticleFilter::Predict(double v, double w, double dt) {
  if (!std::isfinite(v) || !std::isfinite(w) || !std::isfinite(dt) || dt < 0.0) {
    throw InputError("ParticleFilter::Predict(v " + Num(v) + ", w " + Num(w) + ", dt " + Num(dt) +
                     "): expected finite values and dt >= 0");
  }
  std::normal_distribution<double> noise(0.0, 1.0);
  const double sv = options_.motion.sigma_v_mps, sw = options_.motion.sigma_w_radps;
  std::vector<double>&x = poses_.x, &y = poses_.y, &yaw = poses_.yaw;
  for (int i = 0; i < num_particles(); ++i) {
    // Eq. 5 with v and w speeds over dt (see core/odometry.h).
    const double speed = v + sv * noise(rng_);
    const double turn = (w + sw * noise(rng_)) * dt;
    const double heading = yaw[i] + 0.5 * turn;
    x[i] += speed * dt * std::cos(heading);
    y[i] += speed * dt * std::sin(heading);
    yaw[i] = WrapAngle(yaw[i] + turn);
  }
}

void ParticleFilter::PredictOdometry(const std::vector<OdometrySample>& readings) {
  for (std::size_t i = 1; i < readings.size(); ++i) {
    const double v = readings[i].v, w = readings[i].w;
    const double dt = readings[i].timestamp - readings[i - 1].timestamp;
    if (!std::isfinite(v) || !std::isfinite(w) || !std::isfinite(dt) || dt < 0.0) {
      throw InputError("ParticleFilter::PredictOdometry: reading " + std::to_string(i) + " (v " +
                       Num(v) + ", w " + Num(w) + ", dt " + Num(dt) +
                       "): expected finite values and dt >= 0");
    }
  }
  if (!options_.motion.compose_readings) {
    for (std::size_t i = 1; i < readings.size(); ++i) {
      Predict(readings[i].v, readings[i].w, readings[i].timestamp - readings[i - 1].timestamp);
    }
    return;
  }
  if (readings.size() < 2) return;
  const internal::ComposedMotion motion = internal::ComposeReadings(
      readings, options_.motion.sigma_v_mps, options_.motion.sigma_w_radps);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double>&x = poses_.x, &y = poses_.y, &yaw = poses_.yaw;
  for (int i = 0; i < num_particles(); ++i) {
    const Eigen::Vector3d z(noise(rng_), noise(rng_), noise(rng_));
    const Eigen::Vector3d d = motion.mean + motion.sqrt_covariance * z;
    const double c = std::cos(yaw[i]), s = std::sin(yaw[i]);
    x[i] += c * d.x() - s * d.y();
    y[i] += s * d.x() + c * d.y();
    yaw[i] = WrapAngle(yaw[i] + d.z());
  }
}

std::vector<double> ParticleFilter::LogLikelihoods(const std::vector<BearingHeatmap>& heatmaps,
                                                   LikelihoodImplementation implementation) const {
  const std::vector<internal::ObservedClass> observed =
      likelihood_.Prepare(heatmaps, static_cast<int>(map_.class_names.size()));
  std::vector<double> result(num_particles());
  if (implementation == LikelihoodImplementation::kFast) {
    likelihood_.Compute(poses_, heatmaps, observed, visibility_, floor_plan_ptr(), result.data());
  } else {
    for (int i = 0; i < num_particles(); ++i) {
      result[i] = likelihood_.Naive(poses_.x[i], poses_.y[i], poses_.yaw[i], heatmaps, visibility_,
                                    floor_plan_ptr());
    }
  }
  return result;
}

double ParticleFilter::LogLikelihoodAt(const Pose2& T_world_robot,
                                       const std::vector<BearingHeatmap>& heatmaps) const {
  likelihood_.Prepare(heatmaps, static_cast<int>(map_.class_names.size()));
  return likelihood_.Naive(T_world_robot.x, T_world_robot.y, T_world_robot.yaw, heatmaps,
                           visibility_, floor_plan_ptr());
}

BearingHeatmap ParticleFilter::ExpectedHeatmap(const Pose2& T_world_robot, int class_id,
                                               int num_bins) const {
  if (class_id < 1 || class_id > static_cast<int>(map_.class_names.size()) || num_bins < 1) {
    throw InputError("ParticleFilter::ExpectedHeatmap(class " + std::to_string(class_id) + ", " +
                     std::to_string(num_bins) + " bins): expected a class of the map and " +
                     "at least 1 bin");
  }
  return likelihood_.Expected(T_world_robot, class_id, num_bins, visibility_);
}

double ParticleFilter::ReferenceLogLikelihood(
    const std::vector<BearingHeatmap>& heatmaps,
    const std::vector<internal::ObservedClass>& observed) const {
  // s = e = the observed energy, about the number of objects seen.
  double observed_energy = 0.0;
  for (const BearingHeatmap& h : heatmaps) {
    for (double v : h.values) observed_energy += v * v;
  }
  if (!observed.empty()) observed_energy /= observed.front().unit_energy;
  return likelihood_.Combine(observed_energy, observed_energy,
                             std::max(1, static_cast<int>(std::lround(observed_energy))));
}

ParticleFilterSummary ParticleFilter::Update(const std::vector<BearingHeatmap>& heatmaps) {
  const Clock::time_point start = Clock::now();
  const std::vector<internal::ObservedClass> observed =
      likelihood_.Prepare(heatmaps, static_cast<int>(map_.class_names.size()));
  if (uniform_pending_ && sensor_reset_ && options_.sensor_reset.initial_share > 0.0) {
    // The uniform particles are exchangeable, so the last ones give way.
    const int total = num_particles();
    const int count = static_cast<int>(std::lround(options_.sensor_reset.initial_share * total));
    next_.Clear();
    for (int i = 0; i < total - count; ++i) next_.Append(poses_.x[i], poses_.y[i], poses_.yaw[i]);
    int drawn = 0;
    if (options_.sensor_reset.initial_modes == ResetModes::kLikelihood) {
      const std::vector<Pose2> modes =
          internal::LikelihoodModes(likelihood_, heatmaps, observed, visibility_, floor_plan_ptr(),
                                    sample_min_, sample_max_, options_.sensor_reset);
      drawn = sensor_reset_->AppendAround(modes, count, floor_plan_ptr(), rng_, next_);
    } else {
      drawn = sensor_reset_->Append(heatmaps, count, floor_plan_ptr(), rng_, next_);
    }
    AppendUniform(count - drawn);
    poses_.Swap(next_);
    log_w_.assign(poses_.size(), 0.0);
  }
  uniform_pending_ = false;
  const int n = num_particles();
  std::vector<double>& log_likelihood = scratch_log_likelihood_;
  log_likelihood.resize(n);
  likelihood_.Compute(poses_, heatmaps, observed, visibility_, floor_plan_ptr(),
                      log_likelihood.data());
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
  // Relative to a pose explaining the observation exactly, capped so the running means stay
  // finite for any gain.
  const double average_likelihood =
      std::exp(std::min(300.0, max_log - max_prior + std::log(sum) - std::log(prior_sum) -
                                   ReferenceLogLikelihood(heatmaps, observed)));
  mcl_.Observe(average_likelihood);
  summary.effective_sample_size = sum * sum / sum2;
  // Modes are taken before resampling: the weighted cloud is the posterior.
  ParticleFilterSummary modes = SummarizeWeights(w, sum);
  summary.estimate = modes.estimate;
  summary.num_modes = modes.num_modes;
  summary.modes = std::move(modes.modes);
  // A cloud larger than num_particles (ParticleFilterOptions::initial_particles) always comes
  // down to it at its first update.
  if (summary.effective_sample_size < options_.resampling.ess_fraction * n ||
      mcl_.WantsInjection(options_.num_particles) || n > options_.num_particles) {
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
  std::vector<double> w;
  const double total = RelativeWeights(log_w_, w);
  ResampleWeights(w, total, count, nullptr);
}

void ParticleFilter::AppendUniform(int count) {
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int m = 0; m < count; ++m) {
    const Eigen::Vector2d p = SamplePosition();
    next_.Append(p.x(), p.y(), heading(rng_));
  }
}

void ParticleFilter::ResampleWeights(const std::vector<double>& w, double total, int count,
                                     const std::vector<BearingHeatmap>* heatmaps) {
  std::vector<double>& cumulative = scratch_cumulative_;
  total = internal::CumulativeSums(w, num_particles(), cumulative);
  const double inject = mcl_.InjectionFraction();
  next_.Clear();
  if (options_.kld.enabled) {
    count = internal::KldResample(poses_, cumulative, total, options_.kld, options_.num_particles,
                                  rng_, next_);
  }
  const int injected = static_cast<int>(std::lround(inject * count));
  if (!options_.kld.enabled) {
    internal::LowVarianceResample(poses_, cumulative, total, count - injected, rng_, next_);
  } else {
    next_.Resize(count - injected);
  }
  int sensor_reset = 0;
  if (sensor_reset_ && heatmaps && injected > 0) {
    sensor_reset = sensor_reset_->Append(
        *heatmaps, static_cast<int>(std::lround(options_.sensor_reset.share * injected)),
        floor_plan_ptr(), rng_, next_);
  }
  AppendUniform(injected - sensor_reset);
  poses_.Swap(next_);
  log_w_.assign(poses_.size(), 0.0);
  last_injected_ = injected;
  last_sensor_reset_ = sensor_reset;
}

ParticleFilterSummary ParticleFilter::Summarize() const {
  std::vector<double> w;
  const double total = RelativeWeights(log_w_, w);
  ParticleFilterSummary summary = SummarizeWeights(w, total);
  double total2 = 0.0;
  for (int i = 0; i < num_particles(); ++i) total2 += w[i] * w[i];
  summary.effective_sample_size = total * total / total2;
  return summary;
}

ParticleFilterSummary ParticleFilter::SummarizeWeights(const std::vector<double>& w,
                                                       double total) const {
  PoseModes found = FindPoseModes(poses_.x, poses_.y, poses_.yaw, w, total, sample_min_,
                                  sample_max_, options_.modes);
  ParticleFilterSummary summary;
  summary.num_particles = num_particles();
  summary.estimate = found.estimate;
  summary.num_modes = static_cast<int>(found.modes.size());
  summary.modes = std::move(found.modes);
  return summary;
}

std::vector<Pose2> ParticleFilter::Poses() const {
  std::vector<Pose2> poses(num_particles());
  for (int i = 0; i < num_particles(); ++i) {
    poses[i] = Pose2{poses_.x[i], poses_.y[i], poses_.yaw[i]};
  }
  return poses;
}

std::vector<double> ParticleFilter::Weights() const {
  std::vector<double> w;
  const double total = RelativeWeights(log_w_, w);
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
  poses_.Resize(n);
  log_w_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    poses_.x[i] = poses[i].x;
    poses_.y[i] = poses[i].y;
    poses_.yaw[i] = poses[i].yaw;
    log_w_[i] =
        weights[i] > 0.0 ? std::log(weights[i] / total) : -std::numeric_limits<double>::infinity();
  }
}

}  // namespace semloc::localization

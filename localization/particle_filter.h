#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/object_map.h"
#include "core/odometry.h"
#include "core/pose2.h"
#include "localization/floor_plan.h"
#include "localization/internal/likelihood.h"
#include "localization/internal/pose_arrays.h"
#include "localization/internal/resampling.h"
#include "localization/internal/sensor_reset.h"
#include "localization/internal/visibility.h"
#include "localization/particle_filter_options.h"
#include "localization/pose_modes.h"

namespace semloc::localization {

// Which weight computation ParticleFilter::LogLikelihoods runs (both give the same numbers up
// to ~1e-5 relative; the naive one is the reference and the benchmark's baseline).
enum class LikelihoodImplementation {
  // Correlates each observed heatmap with the bump once per update; each particle then looks up
  // its predicted bearings, and renders bins only where two instances' bumps overlap.
  kFast,
  // Renders each particle's whole expected heatmap (eq. 7) and takes the inner products.
  kNaive,
};

// What one update did; the harness decides what to print or plot.
struct ParticleFilterSummary {
  Pose2 estimate;               // the dominant mode's pose (or the heaviest cell's if no mode).
  int num_modes = 0;            // modes holding at least options.modes.min_mass.
  std::vector<PoseMode> modes;  // heaviest first.
  double effective_sample_size = 0.0;  // 1 / sum w^2 after weighting, before resampling.
  bool resampled = false;
  int num_particles = 0;     // after this update (KLD-sampling may change it).
  int num_injected = 0;      // random particles injected at this update's resampling.
  int num_sensor_reset = 0;  // of those, drawn around the observation's grid modes.
  double weight_ms = 0.0;    // wall time of the weights (eq. 6-7).
  double total_ms = 0.0;     // wall time of the whole update.
};

// The particle filter of seed 000 IV over (x, y, yaw): motion model eq. 5, weights eq. 6-7
// from per-class bearing heatmaps, low-variance resampling, and the extensions that
// ParticleFilterOptions describes.
// Not thread-safe; every random draw comes from the generator passed in.
class ParticleFilter {
 public:
  // Starts with InitializeUniform's cloud: poses uniform over the free floor (the FloorPlan's free
  // cells, else the bounding rectangle of the map's landmarks grown by 1 m) and uniform headings.
  // Throws semloc::InputError listing every violation of options.Validate(), of
  // map.Validate(), or "ObjectMap: no landmarks: the particle filter needs at least one".
  ParticleFilter(const ParticleFilterOptions& options, const ObjectMap& map, std::mt19937_64 rng,
                 std::optional<FloorPlan> floor_plan = std::nullopt);

  // Re-draws the cloud uniformly (global localization), equal weights: initial_particles of
  // them when set (the next Update resamples them to num_particles), else num_particles.
  void InitializeUniform();
  // Re-draws all particles from N(pose, diag(sigma_xy_m^2, sigma_xy_m^2, sigma_yaw^2)).
  void InitializeGaussian(const Pose2& T_world_robot, double sigma_xy_m, double sigma_yaw);

  // Prediction update (eq. 5) for one odometry reading: speed v (m/s), turn rate w (rad/s)
  // held for dt seconds, each particle with its own noise. Throws semloc::InputError on
  // non-finite values or dt < 0.
  void Predict(double v, double w, double dt);
  // Predict for every reading of `readings` after the first (see OdometrySample), or all of
  // them at once (MotionNoiseOptions::compose_readings). Throws semloc::InputError as Predict
  // does, naming the reading, before moving any particle.
  void PredictOdometry(const std::vector<OdometrySample>& readings);

  // Perception update (eq. 6-7) and resampling. `heatmaps` holds at most one heatmap per class
  // (any subset of the map's classes; classes without one were not looked for), all with the
  // same number of bins. Throws semloc::InputError naming the heatmap if a class id is not in
  // the map, bin counts differ, a class repeats, or a value is outside [0, 1].
  ParticleFilterSummary Update(const std::vector<BearingHeatmap>& heatmaps);

  // The modes and estimate of the current weighted cloud (no update).
  ParticleFilterSummary Summarize() const;

  // Log-likelihood of every particle for `heatmaps` (validated as in Update), without changing
  // the filter. For tests and benchmarks.
  std::vector<double> LogLikelihoods(const std::vector<BearingHeatmap>& heatmaps,
                                     LikelihoodImplementation implementation) const;
  // Log-likelihood of one pose (naive implementation); e.g. for a brute-force grid posterior.
  double LogLikelihoodAt(const Pose2& T_world_robot,
                         const std::vector<BearingHeatmap>& heatmaps) const;
  // Eq. 7: the heatmap a robot at `T_world_robot` expects for `class_id`, `num_bins` bins.
  BearingHeatmap ExpectedHeatmap(const Pose2& T_world_robot, int class_id, int num_bins) const;
  // Whether the instance `landmark_index` (into map().landmarks) counts as visible from
  // `position` (eq. 7's Phi, plus occlusion when enabled).
  bool IsVisible(const Eigen::Vector2d& position, int landmark_index) const;

  // Low-variance resampling of the current weights to `count` particles, equal weights after.
  // Public for tests; Update calls it when the ESS is low.
  void Resample(int count);

  std::vector<Pose2> Poses() const;
  std::vector<double> Weights() const;  // normalised, same order as Poses().
  // Replaces the cloud (e.g. for tests); weights normalised. Throws semloc::InputError if
  // sizes differ, the cloud is empty or a weight is negative or non-finite.
  void SetParticles(const std::vector<Pose2>& poses, const std::vector<double>& weights);
  int num_particles() const { return poses_.size(); }
  const ParticleFilterOptions& options() const { return options_; }
  const ObjectMap& map() const { return map_; }

 private:
  // Modes and estimate from relative weights w (sum `total`).
  ParticleFilterSummary SummarizeWeights(const std::vector<double>& w, double total) const;
  // Low-variance (or KLD) resampling from relative weights w (sum `total`), with injection;
  // sensor resetting draws from `heatmaps` when given.
  void ResampleWeights(const std::vector<double>& w, double total, int count,
                       const std::vector<BearingHeatmap>* heatmaps);
  // Appends `count` fresh poses, uniform over the free floor and headings, to next_.
  void AppendUniform(int count);
  // The log-likelihood of a pose explaining `heatmaps` exactly (augmented MCL's reference).
  double ReferenceLogLikelihood(const std::vector<BearingHeatmap>& heatmaps,
                                const std::vector<internal::ObservedClass>& observed) const;
  Eigen::Vector2d SamplePosition();
  const FloorPlan* floor_plan_ptr() const { return floor_plan_ ? &*floor_plan_ : nullptr; }

  ParticleFilterOptions options_;
  ObjectMap map_;
  std::mt19937_64 rng_;
  std::optional<FloorPlan> floor_plan_;
  Eigen::Vector2d sample_min_, sample_max_;
  internal::VisibilityTable visibility_;
  internal::LikelihoodModel likelihood_;
  internal::AugmentedMcl mcl_;
  // Sensor resetting's grid over the floor (none when injection is off or the share is 0).
  std::optional<internal::SensorReset> sensor_reset_;
  // The particles, structure of arrays, and per-update scratch (no allocation per update).
  internal::PoseArrays poses_;
  std::vector<double> log_w_;
  std::vector<double> scratch_log_likelihood_, scratch_weight_, scratch_cumulative_;
  internal::PoseArrays next_;
  int last_injected_ = 0, last_sensor_reset_ = 0;
  // The cloud is uniform and awaits its first update (SensorResetOptions::initial_share).
  bool uniform_pending_ = false;
};

}  // namespace semloc::localization
